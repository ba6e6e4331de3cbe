#pragma once
// The one CSV reader (RFC 4180): fields may be quoted with "..." (a quote
// inside doubled), quoted fields may hold commas and line breaks, lines may end
// in \n or \r\n. Each record keeps the line it started on, so that problems can
// be reported as FILE:LINE. Used for the votes files (docs/session-format.md)
// by the kiosk and by the analysis.
#include <string>
#include <string_view>
#include <vector>

namespace lf {

struct CsvRecord {
  int line = 0;  // 1-based line where the record starts
  std::vector<std::string> fields;
  std::string error;  // non-empty: the record could not be read (e.g. unterminated quote)
};

// Splits a whole text into records; a record that cannot be read keeps its
// problem in `error`. Blank lines are skipped, a UTF-8 byte-order mark at the
// start is ignored. A last line without a line break is still a record;
// `complete_last_line` says whether the text ended with one.
std::vector<CsvRecord> parse_csv(std::string_view text, bool* complete_last_line = nullptr);

// The same, but the first record that cannot be read throws InputError
// "SOURCE:LINE: reason" (for readers that refuse such a file outright).
std::vector<CsvRecord> parse_csv(std::string_view text, const std::string& source,
                                 bool* complete_last_line = nullptr);

// Reads a whole file; throws lf::InputError naming the file when it cannot.
std::string read_text_file(const std::string& path);

// A field as CSV: unchanged, or quoted when it holds , " CR or LF.
std::string csv_field(const std::string& value);

}  // namespace lf
