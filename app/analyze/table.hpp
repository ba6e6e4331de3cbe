#pragma once
// A report table: shown in report.md with rounded numbers, written as CSV
// with full precision. Every table of the report is both.
#include <string>
#include <vector>

namespace lfapp::report {

struct Cell {
  std::string md;   // as shown in report.md
  std::string csv;  // as written to the CSV file
};

Cell text(const std::string& s);
Cell number(double v, int decimals, bool sign = false);  // NaN -> "inconclusive"/"" per `missing`
Cell percent(double v);                                  // "37.50 %"
Cell count(double v);                                    // "4", "4.5"
Cell missing(const std::string& md);                     // e.g. "Inconclusive", CSV empty
// A statistic the panel is too small for: "n/a (needs at least N participants)"
// in report.md and in the CSV (docs/analysis.md, "Small panels").
Cell not_available(int needed, const char* who = "participants");
std::string not_available_text(int needed, const char* who = "participants");

struct Table {
  std::string id;     // file name of its CSV (without .csv)
  std::string title;  // caption
  std::vector<std::string> header;
  std::vector<std::vector<Cell>> rows;
  void add(std::vector<Cell> row) { rows.push_back(std::move(row)); }
};

std::string to_markdown(const Table& t);
std::string to_csv(const Table& t);

// printf(FMT, v) as a string, for the report's numbers.
std::string format_number(const char* fmt, double v);
// The prefix of a test's table ids: "t1-", "t2-", ...
std::string test_prefix(int test);

// A name that is safe as a file name ("SSP vs SSPB" -> "ssp-vs-sspb").
std::string slug(const std::string& s);

}  // namespace lfapp::report
