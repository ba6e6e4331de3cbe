// The README's "complete small study" (examples/study), run as the README
// writes it: batch with practice pairs, three scripted participants, analyze;
// a simulated panel's screening; the adaptive twin. The README's quoted
// sentence and screening rows must be what the commands print.
#include <doctest/doctest.h>

#include <algorithm>
#include <map>
#include <sstream>

#include "lfview/study/votes_file.hpp"
#include "support/run_command.hpp"

namespace {

const std::string kSource = LFVIEW_SOURCE_DIR;
const std::string kStudy = kSource + "/examples/study/";

std::vector<std::string> cells(const std::string& line) {
  std::vector<std::string> out;
  std::stringstream in(line.substr(1));
  for (std::string cell; std::getline(in, cell, '|');) {
    const size_t a = cell.find_first_not_of(' '), b = cell.find_last_not_of(' ');
    out.push_back(a == std::string::npos ? "" : cell.substr(a, b - a + 1));
  }
  return out;
}

// The Markdown table whose header line starts with `header_start`, at or after `from`:
// participant -> column header -> cell.
using Table = std::map<std::string, std::map<std::string, std::string>>;
Table table_at(const std::string& md, const std::string& header_start, size_t from = 0) {
  Table t;
  size_t at = md.find(header_start, from);
  REQUIRE_MESSAGE(at != std::string::npos, header_start);
  std::stringstream in(md.substr(at));
  std::string line;
  std::getline(in, line);
  const auto header = cells(line);
  std::getline(in, line);  // |---|
  while (std::getline(in, line) && line.rfind("| ", 0) == 0) {
    const auto row = cells(line);
    for (size_t c = 0; c < header.size() && c < row.size(); ++c) t[row[0]][header[c]] = row[c];
  }
  return t;
}

// Every cell the README shows equals the report's cell under the same header.
void check_readme_rows(const Table& readme, const Table& report) {
  REQUIRE_FALSE(readme.empty());
  // No structured bindings: doctest's CAPTURE is a lambda, and clang 14 (the
  // sanitizer builds) cannot capture them.
  for (const auto& row : readme) {
    const std::string& who = row.first;
    CAPTURE(who);
    REQUIRE(report.count(who));
    for (const auto& cell : row.second) {
      const std::string& header = cell.first;
      CAPTURE(header);
      REQUIRE(report.at(who).count(header));
      CHECK(report.at(who).at(header) == cell.second);
    }
  }
}

void run_ok(const std::vector<std::string>& args) {
  const auto r = lftest::run_lfview(args);
  INFO(args[0] << " " << (args.size() > 1 ? args[1] : "") << ": " << r.out << r.err);
  REQUIRE(r.exit_code == 0);
}

void vote_three(const std::string& session) {
  for (const char* p : {"P01", "P02", "P03"})
    run_ok({"vote", session, "--participant", p, "--script", kStudy + "script.txt"});
}

}  // namespace

TEST_CASE("README study: practice pairs, the screening table and the adaptive twin, as written") {
  const std::string out = lftest::scratch_dir("study-example");
  const std::string readme = lftest::read_text(kSource + "/README.md");
  const size_t section = readme.find("### A complete small study");
  REQUIRE(section != std::string::npos);

  run_ok({"batch", kStudy + "plan.json", "-o", out + "/study", "-q"});
  vote_three(out + "/study/session.json");
  const auto rows = lf::read_votes_file(out + "/study/session-votes.csv");
  CHECK(rows.size() == 36);
  CHECK(std::count_if(rows.begin(), rows.end(), [](auto& r) { return r.trial[0] == 'T'; }) == 6);
  run_ok({"analyze", out + "/study/session-votes.csv", "--session", out + "/study/session.json",
          "-o", out + "/study-report", "--no-charts", "--bootstrap", "500"});
  const std::string report = lftest::read_text(out + "/study-report/report.md");
  const std::string read =
      "36 votes read, 6 of them training (not analysed); 30 test votes from 3 participants";
  CHECK(report.find(read) != std::string::npos);
  std::string readme_text = readme.substr(section);  // as prose: lines joined
  std::replace(readme_text.begin(), readme_text.end(), '\n', ' ');
  CHECK(readme_text.find(read) != std::string::npos);
  check_readme_rows(table_at(readme, "| Participant | Votes |", section),
                    table_at(report, "| Participant | Votes |"));

  // The simulated panel: the README's rows, careless voters S02 and S13 for review.
  run_ok({"simulate", "votes", "-o", out + "/sim-votes.csv"});
  run_ok({"analyze", out + "/sim-votes.csv", "-o", out + "/sim-report", "--no-charts",
          "--bootstrap", "500"});
  const Table sim = table_at(lftest::read_text(out + "/sim-report/report.md"), "| Participant |");
  check_readme_rows(table_at(readme, "| Participant | XY/YX", section), sim);
  int review = 0;
  for (const auto& [who, columns] : sim) review += columns.at("Recommendation") == "review";
  CHECK(review == 2);

  // The adaptive twin: six test trials each, the same votes format, nothing new to analyse.
  run_ok({"batch", kStudy + "adaptive-plan.json", "-o", out + "/study-adaptive", "-q"});
  vote_three(out + "/study-adaptive/session.json");
  run_ok({"analyze", out + "/study-adaptive/session-votes.csv", "--session",
          out + "/study-adaptive/session.json", "-o", out + "/study-adaptive-report", "--no-charts",
          "--bootstrap", "500"});
  CHECK(lftest::read_text(out + "/study-adaptive-report/report.md")
            .find("24 votes read, 6 of them training (not analysed); 18 test votes from 3 "
                  "participants") != std::string::npos);
}
