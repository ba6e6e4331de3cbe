#pragma once
// Writes the report of `lfview analyze`: REPORT_DIR/report.md with the
// thesis-shaped tables, REPORT_DIR/tables/*.csv (every table of the report)
// and REPORT_DIR/charts/*.png (winning pairs per test, JOD scales).
#include <string>
#include <vector>

#include "analyze/table.hpp"
#include "lfview/analysis/analysis.hpp"
#include "lfview/analysis/votes.hpp"

namespace lfapp::report {

struct ReportInput {
  std::vector<std::string> files;  // votes files
  std::string session_file;        // empty: none
  int rows_read = 0;               // good rows, training included
  std::vector<lf::analysis::BadRow> skipped;
  const lf::analysis::Dataset* data = nullptr;
  const lf::analysis::Analysis* analysis = nullptr;
  bool charts = true;
  std::vector<std::pair<std::string, std::string>> excluded;  // participant, why
  std::string presentation_note;  // how the session presented the pairs, when it matters
};

struct ReportFiles {
  std::vector<std::string> tables, charts;  // paths written, relative to the report folder
};

// Creates the folder when missing; every file is written atomically.
ReportFiles write_report(const ReportInput& in, const std::string& dir);

// The tables of one test, in report order (exposed for tests).
std::vector<Table> test_report_tables(const ReportInput& in, int test);

}  // namespace lfapp::report
