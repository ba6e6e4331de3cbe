#include "analyze/report.hpp"

#include <filesystem>
#include <set>

#include "analyze/report_sections.hpp"
#include "lfview/image/image_io.hpp"
#include "lfview/util/error.hpp"

namespace lfapp::report {

std::vector<Table> test_report_tables(const ReportInput& in, int test) {
  std::vector<std::string> charts;
  return test_section(in, test, "", false, &charts).tables;
}

ReportFiles write_report(const ReportInput& in, const std::string& dir) {
  namespace fs = std::filesystem;
  std::error_code ec;
  fs::create_directories(fs::path(dir) / "tables", ec);
  if (!ec && in.charts) fs::create_directories(fs::path(dir) / "charts", ec);
  if (ec) throw lf::InputError("cannot create the report folder '" + dir + "': " + ec.message());
  ReportFiles files;
  std::vector<Section> sections = {overview_section(in), screening_section(in)};
  for (size_t t = 0; t < in.data->tests.size(); ++t)
    sections.push_back(test_section(in, static_cast<int>(t), dir, in.charts, &files.charts));
  std::string md;
  std::set<std::string> ids;
  for (Section& s : sections) {
    md += s.markdown;
    for (Table& t : s.tables) {
      std::string id = t.id;
      for (int k = 2; !ids.insert(id).second; ++k) id = t.id + "-" + std::to_string(k);
      const std::string rel = "tables/" + id + ".csv";
      lf::save_text_atomically((fs::path(dir) / rel).string(), to_csv(t));
      files.tables.push_back(rel);
    }
  }
  md +=
      "---\nEvery table above is also in `tables/` as CSV (full precision); charts are in "
      "`charts/`.\n";
  lf::save_text_atomically((fs::path(dir) / "report.md").string(), md);
  return files;
}

}  // namespace lfapp::report
