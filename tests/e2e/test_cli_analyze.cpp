// `lfview analyze` end to end: the example session, bad rows, reproducible
// bootstrap, and the votes-only mode.
#include <doctest/doctest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>

#include "lfview/image/image_io.hpp"
#include "lfview/util/csv.hpp"
#include "support/run_command.hpp"

namespace {

const std::string kExample = std::string(LFVIEW_SOURCE_DIR) + "/examples/analysis/";

std::string slurp(const std::string& p) {
  return lf::read_text_file(p);
}

void write(const std::string& path, const std::string& text) {
  std::ofstream(path) << text;
}

}  // namespace

TEST_CASE("cli analyze: the example session gives the report, its CSV tables and charts") {
  const std::string dir = lftest::scratch_dir("analyze-example") + "/report";
  const auto r = lftest::run_lfview({"analyze", kExample + "votes.csv", "--session",
                                     kExample + "session.json", "-o", dir, "--bootstrap", "500"});
  INFO(r.err);
  REQUIRE(r.exit_code == 0);
  const std::string md = slurp(dir + "/report.md");
  for (const char* heading :
       {"## Observer screening", "## Test 1: SSP vs SSPB", "### Individual analysis",
        "### Group analysis", "## Test 2: SSPB: patch size", "#### bike",
        "### Average over contents: all contents", "### Scheffe's paired comparison",
        "### Quality scales in JOD", "Yardstick (Tukey HSD"})
    CHECK_MESSAGE(md.find(heading) != std::string::npos, heading);
  // The two simulated misfits are flagged.
  CHECK(md.find("| P07 |") != std::string::npos);
  for (const char* who : {"| P07 |", "| P11 |"}) {
    const size_t row = md.find(who);
    REQUIRE(row != std::string::npos);
    CHECK(md.substr(row, md.find('\n', row) - row).find("| review |") != std::string::npos);
  }
  CHECK(md.find("2 participant(s) recommended for review") != std::string::npos);
  // The markers are explained.
  CHECK(md.find("**(-)** marks image A") != std::string::npos);
  // Scheffe's main-effect column says what it holds (it was headed "alpha", which reads as the
  // regularisation of DM/DB).
  const auto effects = lf::parse_csv(slurp(dir + "/tables/t3-scheffe-fredo-effects.csv"));
  REQUIRE(effects.size() > 1);
  CHECK(effects[0].fields[1] == "Main effect (average preference, -3..3)");
  CHECK(md.find("Main effects (alpha)") == std::string::npos);
  // Nothing was pre-selected in this session: no presentation note.
  CHECK(md.find("Presentation: ") == std::string::npos);
  // Every table has its CSV; charts are real PNGs.
  CHECK(std::filesystem::exists(dir + "/tables/t1-individual.csv"));
  CHECK(std::filesystem::exists(dir + "/tables/t3-average-all-contents.csv"));
  CHECK(std::filesystem::exists(dir + "/tables/screening.csv"));
  for (const char* chart : {"t1-winning-groups.png", "t3-winning-pairs.png", "t3-jod.png"}) {
    const lf::Image img = lf::load_image(dir + "/charts/" + chart);
    CHECK(img.width() >= 900);
  }
  // An inconclusive group keeps its GC and GS (spec voting.md), marked as such beside them.
  const auto groups = lf::parse_csv(slurp(dir + "/tables/t3-content-fredo-groups.csv"));
  int inconclusive = 0;
  for (const auto& row : groups)
    if (row.fields.back() == "Inconclusive") {
      ++inconclusive;
      REQUIRE(row.fields.size() == 7);
      CHECK(std::stod(row.fields[4]) > 0);             // GC, a percentage
      CHECK(std::isfinite(std::stod(row.fields[5])));  // GS, a number
    }
  CHECK(inconclusive > 0);
  const auto csv = lf::parse_csv(slurp(dir + "/tables/t1-individual.csv"));
  REQUIRE(csv.size() == 5);  // header, ssp, sspb, Draw, Total
  CHECK(csv[0].fields[0] == "Winner");
  CHECK(csv[4].fields[1] == "12");
}

TEST_CASE("cli analyze: the same seed gives the same JOD intervals") {
  const std::string base = lftest::scratch_dir("analyze-seed");
  for (const char* name : {"a", "b"}) {
    const auto r = lftest::run_lfview({"analyze", kExample + "votes.csv", "--session",
                                       kExample + "session.json", "-o", base + "/" + name,
                                       "--bootstrap", "500", "--seed", "7", "--no-charts"});
    REQUIRE(r.exit_code == 0);
  }
  CHECK(slurp(base + "/a/tables/t3-jod-fredo.csv") == slurp(base + "/b/tables/t3-jod-fredo.csv"));
  CHECK_FALSE(std::filesystem::exists(base + "/a/charts"));
}

TEST_CASE("cli analyze: malformed rows are refused with file and line, or skipped and counted") {
  const std::string dir = lftest::scratch_dir("analyze-bad");
  std::string text = slurp(kExample + "votes.csv");
  std::istringstream in(text);
  std::string line, out;
  for (int n = 1; std::getline(in, line); ++n) {
    if (n == 3) line = "P01,analysis-example,1,2,x,XY,a.png";  // wrong column count
    out += line + "\n";
    if (n == 6)
      out +=
          "P99,analysis-example,1,1,ssp-sspb-bike-9,XY,stimuli/bike-ssp-9.png,"
          "stimuli/bike-sspb-9-13.png,5,100,2026-12-15T10:00:00.000Z\n";  // line 7: score
    if (n == 8)
      out +=
          "P99,analysis-example,1,1,ssp-sspb-bike-7,RL,stimuli/bike-ssp-7.png,"
          "stimuli/bike-sspb-7-9.png,1,100,2026-12-15T10:00:00.000Z\n";  // line 10: order
  }
  write(dir + "/bad.csv", out);
  const auto refused =
      lftest::run_lfview({"analyze", dir + "/bad.csv", "--session", kExample + "session.json", "-o",
                          dir + "/r", "--no-charts"});
  CHECK(refused.exit_code == 2);
  CHECK(refused.err.find("bad.csv:3: 7 columns, expected 11") != std::string::npos);
  CHECK(refused.err.find("bad.csv:7: score '5' is not an integer in -3..3") != std::string::npos);
  CHECK(refused.err.find("bad.csv:10: order 'RL' is not XY or YX") != std::string::npos);
  CHECK(refused.err.find("3 malformed row(s)") != std::string::npos);
  CHECK(refused.err.find("--skip-bad-rows") != std::string::npos);
  CHECK_FALSE(std::filesystem::exists(dir + "/r/report.md"));
  const auto skipped =
      lftest::run_lfview({"analyze", dir + "/bad.csv", "--session", kExample + "session.json", "-o",
                          dir + "/r", "--no-charts", "--skip-bad-rows", "--bootstrap", "500"});
  INFO(skipped.err);
  REQUIRE(skipped.exit_code == 0);
  CHECK(skipped.err.find("skipped 3 malformed row(s)") != std::string::npos);
  CHECK(slurp(dir + "/r/report.md").find("**3 malformed rows were skipped**") != std::string::npos);
  CHECK(slurp(dir + "/r/tables/bad-rows.csv").find("bad.csv,7,score '5'") != std::string::npos);
}

TEST_CASE("cli analyze: votes alone, and the errors of its options") {
  const std::string dir = lftest::scratch_dir("analyze-votes-only");
  const auto r = lftest::run_lfview(
      {"analyze", kExample + "votes.csv", "-o", dir + "/r", "--no-charts", "--bootstrap", "500"});
  INFO(r.err);
  REQUIRE(r.exit_code == 0);
  const std::string md = slurp(dir + "/r/report.md");
  CHECK(md.find("no session file: image paths name the conditions") != std::string::npos);
  CHECK(md.find("| image A (-) |") != std::string::npos);
  // Without a session the levels are unknown: no average puts each content's k-th image into
  // "level k" (the charts then go per content, by image name).
  CHECK(md.find("### Average over contents") == std::string::npos);
  CHECK(md.find("level 1") == std::string::npos);
  const auto few = lftest::run_lfview(
      {"analyze", kExample + "votes.csv", "-o", dir + "/x", "--bootstrap", "100"});
  CHECK(few.exit_code == 2);
  CHECK(few.err.find("--bootstrap 100: must be an integer 500..1000000") != std::string::npos);
  write(dir + "/header.csv", "who,what\n");
  const auto header = lftest::run_lfview({"analyze", dir + "/header.csv", "-o", dir + "/y"});
  CHECK(header.exit_code == 2);
  CHECK(header.err.find("header.csv:1: the header is 'who,what'") != std::string::npos);
  const auto wrong = lftest::run_lfview(
      {"analyze", kExample + "votes.csv", "--session", dir + "/header.csv", "-o", dir + "/z"});
  CHECK(wrong.exit_code == 2);
  CHECK(wrong.err.find("not valid JSON") != std::string::npos);
}

TEST_CASE("cli analyze: reads the session files that lfview batch writes") {
  const std::string dir = lftest::scratch_dir("analyze-batch");
  const auto batch =
      lftest::run_lfview({"batch", std::string(LFVIEW_SOURCE_DIR) + "/examples/tiny-plan.json",
                          "-o", dir + "/stimuli", "-q"});
  REQUIRE(batch.exit_code == 0);
  const auto session = nlohmann::json::parse(slurp(dir + "/stimuli/session.json"));
  std::map<std::string, std::string> path;
  for (const auto& im : session["images"]) path[im["id"]] = im["path"];
  std::string votes =
      "participant,session,version,trial,pair_id,order,left,right,score,rt_ms,time_utc\n";
  int trial = 0;
  for (int p = 1; p <= 3; ++p)
    for (const auto& t : session["tests"])
      for (const auto& pr : t["pairs"]) {
        const std::string a = path[pr["a"]], b = path[pr["b"]], id = pr["id"];
        // B (larger patch size or SSPB) is preferred, a little less in YX.
        votes += "P" + std::to_string(p) + ",tiny,1," + std::to_string(++trial) + "," + id +
                 ",XY," + a + "," + b + ",2,800,2026-12-15T10:00:00.000Z\n";
        votes += "P" + std::to_string(p) + ",tiny,1," + std::to_string(++trial) + "," + id +
                 ",YX," + b + "," + a + "," + std::to_string(p == 3 ? 1 : -1) +
                 ",800,2026-12-15T10:00:00.000Z\n";
      }
  write(dir + "/votes.csv", votes);
  const auto r =
      lftest::run_lfview({"analyze", dir + "/votes.csv", "--session", dir + "/stimuli/session.json",
                          "-o", dir + "/report", "--no-charts", "--bootstrap", "500"});
  INFO(r.err);
  REQUIRE(r.exit_code == 0);
  const std::string md = slurp(dir + "/report/report.md");
  CHECK(md.find("## Test 1: SSP vs SSPB") != std::string::npos);
  CHECK(md.find("| sspb (+) | 4 |") !=
        std::string::npos);  // 2 pairs x 2 orders, all won by SSPB (P3 dissents in YX)
  CHECK(md.find("| ps=3, ws=3 |") != std::string::npos);
  CHECK(md.find("## Test 2: SSPB: patch size") != std::string::npos);
}

// Security: the votes' session column becomes a chart title, which gnuplot
// used to receive in double quotes, where `...` runs a shell command.
TEST_CASE("cli analyze: a session name with backquotes runs no command") {
  const std::string dir = lftest::scratch_dir("analyze-inject");
  const std::string victim = dir + "/PWNED";
  std::string votes = slurp(kExample + "votes.csv");
  const std::string evil = ",x`touch$IFS" + victim + "`,";
  for (size_t at = votes.find(",analysis-example,"); at != std::string::npos;
       at = votes.find(",analysis-example,", at + evil.size()))
    votes.replace(at, std::string(",analysis-example,").size(), evil);
  write(dir + "/votes.csv", votes);
  const auto r = lftest::run_lfview(
      {"analyze", dir + "/votes.csv", "-o", dir + "/report", "--bootstrap", "500"});
  INFO(r.err);
  CHECK(r.exit_code == 0);
  CHECK(std::filesystem::exists(dir + "/report/report.md"));
  CHECK_FALSE(std::filesystem::exists(victim));
}

TEST_CASE(
    "cli analyze: one participant gets n/a where a statistic needs a panel, in the report and the "
    "CSV") {
  const std::string dir = lftest::scratch_dir("analyze-one");
  std::istringstream in(slurp(kExample + "votes.csv"));
  std::string line, out;
  for (int n = 1; std::getline(in, line); ++n)
    if (n == 1 || line.rfind("P01,", 0) == 0) out += line + "\n";
  write(dir + "/one.csv", out);
  const auto r =
      lftest::run_lfview({"analyze", dir + "/one.csv", "--session", kExample + "session.json", "-o",
                          dir + "/report", "--bootstrap", "500", "--no-charts"});
  INFO(r.err);
  REQUIRE(r.exit_code == 0);
  const std::string md = slurp(dir + "/report/report.md");
  CHECK(md.find("95 % confidence intervals and p-values: n/a (needs at least 5 participants)") !=
        std::string::npos);
  CHECK(md.find("F tests, p and the yardstick: n/a (needs at least 3 participants)") !=
        std::string::npos);
  CHECK(md.find("< 0.0001") == std::string::npos);  // no p-value from a single participant
  const auto jod = lf::parse_csv(slurp(dir + "/report/tables/t3-jod-fredo.csv"));
  REQUIRE(jod.size() > 1);
  CHECK(jod[1].fields[2] == "n/a (needs at least 5 participants)");
  const auto p_values = lf::parse_csv(slurp(dir + "/report/tables/t3-jod-fredo-p.csv"));
  REQUIRE(p_values.size() > 1);
  CHECK(p_values[1].fields[3] == "n/a (needs at least 5 participants)");
  const auto anova = lf::parse_csv(slurp(dir + "/report/tables/t1-scheffe-fredo-anova.csv"));
  REQUIRE(anova.size() > 1);
  CHECK(anova[1].fields[0] == "Main effects");
  CHECK(anova[1].fields[4] == "n/a (needs at least 3 participants)");  // F
  CHECK(anova[1].fields[5] == "n/a (needs at least 3 participants)");  // p
  const auto screening = lf::parse_csv(slurp(dir + "/report/tables/screening.csv"));
  REQUIRE(screening.size() == 2);
  CHECK(screening[1].fields[9] == "n/a (needs at least 5 participants)");  // dist_L, not 0.00
}

TEST_CASE("cli analyze: --exclude leaves participants out and the report says who and why") {
  const std::string dir = lftest::scratch_dir("analyze-exclude");
  write(dir + "/out.txt", "# careless\nP11 answered every pair the other way round\n");
  const auto r =
      lftest::run_lfview({"analyze", kExample + "votes.csv", "--session", kExample + "session.json",
                          "-o", dir + "/report", "--bootstrap", "500", "--no-charts", "--exclude",
                          "P07", "--exclude-file", dir + "/out.txt"});
  INFO(r.err);
  REQUIRE(r.exit_code == 0);
  const std::string md = slurp(dir + "/report/report.md");
  CHECK(md.find("P07 (given on the command line); P11 (answered every pair the other way round)") !=
        std::string::npos);
  CHECK(md.find("| P07 |") == std::string::npos);
  CHECK(md.find("from 10 participants") != std::string::npos);
  const auto bad = lftest::run_lfview(
      {"analyze", kExample + "votes.csv", "-o", dir + "/r2", "--exclude", "P99"});
  CHECK(bad.exit_code == 2);
  CHECK(bad.err.find("--exclude P99: no participant") != std::string::npos);
}

TEST_CASE("cli analyze: a report that fails while being written leaves the earlier one whole") {
  namespace fs = std::filesystem;
  const std::string dir = lftest::scratch_dir("analyze-set") + "/report";
  auto r = lftest::run_lfview(
      {"analyze", kExample + "votes.csv", "-o", dir, "--no-charts", "--bootstrap", "500", "-q"});
  REQUIRE(r.exit_code == 0);
  std::map<std::string, std::string> before;
  for (const auto& e : fs::recursive_directory_iterator(dir))
    if (e.is_regular_file()) before[e.path().string()] = slurp(e.path().string());
  // report.md is written last: a folder in its place fails the run after
  // every table of the new (other seed's) report was written.
  fs::remove(dir + "/report.md");
  fs::create_directory(dir + "/report.md");
  r = lftest::run_lfview({"analyze", kExample + "votes.csv", "-o", dir, "--no-charts",
                          "--bootstrap", "500", "--seed", "9", "-q"});
  CHECK(r.exit_code == 2);
  CHECK(r.err.find("report.md") != std::string::npos);
  std::map<std::string, std::string> after;
  for (const auto& e : fs::recursive_directory_iterator(dir))
    if (e.is_regular_file()) after[e.path().string()] = slurp(e.path().string());
  before.erase(dir + "/report.md");
  CHECK(after == before);  // no table of the failed run, no temporary
}

TEST_CASE(
    "cli analyze: a session's pre-selected level and minimum viewing time are said in the report") {
  const std::string dir = lftest::scratch_dir("analyze-presentation");
  auto session = nlohmann::json::parse(slurp(kExample + "session.json"));
  session["presentation"] = {{"default_score", 0}, {"min_view_ms", 800}};
  write(dir + "/session.json", session.dump(1));
  const auto r =
      lftest::run_lfview({"analyze", kExample + "votes.csv", "--session", dir + "/session.json",
                          "-o", dir + "/report", "--bootstrap", "500", "--no-charts"});
  INFO(r.err);
  REQUIRE(r.exit_code == 0);
  CHECK(slurp(dir + "/report/report.md")
            .find("Presentation: the scale started at 0 for every pair "
                  "(presentation.default_score), so a vote may not be a choice; votes were "
                  "possible after 800 ms (presentation.min_view_ms).") != std::string::npos);
}
