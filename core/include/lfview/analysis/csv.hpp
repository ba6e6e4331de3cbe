#pragma once
// A small, careful reader of comma-separated text (RFC 4180): fields may be
// quoted with "..." (a quote inside doubled), quoted fields may hold commas
// and line breaks, lines may end in \n or \r\n. Each record keeps the line
// it started on, so that problems can be reported as FILE:LINE.
#include <string>
#include <string_view>
#include <vector>

namespace lf::analysis {

struct CsvRecord {
  int line = 0;  // 1-based line where the record starts
  std::vector<std::string> fields;
  std::string error;  // non-empty: the record could not be read (e.g. unterminated quote)
};

// Blank lines are skipped. A UTF-8 byte-order mark at the start is ignored.
std::vector<CsvRecord> parse_csv(std::string_view text);

// Reads a whole file; throws lf::InputError naming the file when it cannot.
std::string read_text_file(const std::string& path);

// A field as it must be written in a CSV file (quoted when needed).
std::string csv_field(const std::string& value);

}  // namespace lf::analysis
