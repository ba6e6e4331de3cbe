#pragma once
// Minimal RFC 4180 CSV: records of fields, quoted fields with "" escapes and
// line breaks inside quotes. Used for the votes files (docs/session-format.md).
#include <string>
#include <vector>

namespace lf {

struct CsvRecord {
  int line = 0;  // 1-based line where the record starts
  std::vector<std::string> fields;
};

// Splits a whole text into records. A last line without a line break is still
// a record; `complete_last_line` says whether the text ended with one. Throws
// InputError "SOURCE:LINE: ..." for an unterminated quote.
std::vector<CsvRecord> parse_csv(const std::string& text, const std::string& source,
                                 bool* complete_last_line = nullptr);

// A field as CSV: unchanged, or quoted when it holds , " CR or LF.
std::string csv_field(const std::string& value);

}  // namespace lf
