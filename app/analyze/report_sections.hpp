#pragma once
// The pieces of the report: tables per section and the charts of a test.
#include <string>
#include <vector>

#include "analyze/report.hpp"

namespace lfapp::report {

// A section of report.md: text with tables and charts between them.
struct Section {
  std::string markdown;  // the tables are already in it (to_markdown)
  std::vector<Table> tables;
};

// Appends a table to the section (markdown and CSV list).
void put(Section& s, Table t);

std::string class_label(const lf::analysis::ClassRow& c);
std::string image_label(const lf::analysis::Dataset& d, const lf::analysis::TestTables& t,
                        int stimulus);

Section overview_section(const ReportInput& in);
Section screening_section(const ReportInput& in);
Section test_section(const ReportInput& in, int test, const std::string& chart_dir, bool charts,
                     std::vector<std::string>* chart_files);

// Scheffe's ANOVA and the JOD scales of a test, appended to its section.
void scheffe_part(Section& s, const ReportInput& in, int test);
void jod_part(Section& s, const ReportInput& in, int test);

// Charts of a test (return the file names written, relative to the report).
std::vector<std::string> class_chart(const ReportInput& in, int test, const std::string& dir);
std::vector<std::string> parameter_charts(const ReportInput& in, int test, const std::string& dir);
std::vector<std::string> jod_chart(const ReportInput& in, int test, const std::string& dir);

}  // namespace lfapp::report
