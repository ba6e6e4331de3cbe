// The whole journey of a subjective test, through the real binary:
// plan -> `lfview batch` (stimuli + session) -> scripted headless `lfview vote`
// sessions -> `lfview analyze` -> a report that names the right algorithms
// and parameters.
#include <doctest/doctest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "support/run_command.hpp"

namespace {

std::string slurp(const std::string& path) {
  return lftest::read_text(path);
}

// A script that starts the session and votes `scores` in turn (the rating of
// the right image), each after a short look and the gray interstitial.
std::string vote_script(const std::vector<int>& scores) {
  std::string s = "key Enter\n";
  for (int v : scores) {
    s += "wait 700\nvote ";
    s += std::to_string(v);
    s += "\nwait 500\n";
  }
  return s;
}

}  // namespace

TEST_CASE("journey: plan -> batch -> vote -> analyze names the algorithms and parameters") {
  const std::string dir = lftest::scratch_dir("journey");
  std::ofstream(dir + "/plan.json") << R"({
    "lfview_plan": 1, "name": "journey", "seed": 11, "image_height": 90,
    "presentation": { "interstitial_ms": 500 },
    "contents": { "scene": { "demo": { "mi": 15, "rows": 6, "cols": 8 } } },
    "tests": [
      { "id": "ssp-vs-sspb", "title": "SSP vs SSPB", "rule": "against",
        "a": { "algorithm": "ssp" }, "b": { "algorithm": "sspb" },
        "cases": [ { "content": "scene", "ps": 3 }, { "content": "scene", "ps": 5 } ] },
      { "id": "sspb-ps", "title": "SSPB: patch size", "rule": "combinations",
        "images": [ { "content": "scene", "algorithm": "sspb", "ps": 3 },
                    { "content": "scene", "algorithm": "sspb", "ps": 5 } ] }
    ] })";
  auto r = lftest::run_lfview({"batch", dir + "/plan.json", "-o", dir + "/stimuli", "-q"});
  INFO(r.out << r.err);
  REQUIRE(r.exit_code == 0);
  const std::string session = dir + "/stimuli/session.json";
  REQUIRE(std::filesystem::exists(session));

  // Three participants, 6 presentations each (3 pairs in both orders).
  const std::string votes = dir + "/votes.csv";
  const std::vector<std::vector<int>> scores = {
      {2, -2, 1, -1, 3, -3}, {1, -1, 2, -2, 0, 0}, {3, -3, 2, -1, 1, -2}};
  for (size_t p = 0; p < scores.size(); ++p) {
    const std::string id = std::to_string(p + 1);
    const std::string script = dir + "/script" + id + ".txt";
    std::ofstream(script) << vote_script(scores[p]);
    r = lftest::run_lfview({"vote", session, "--participant", std::string("p").append(id),
                            "--votes", votes, "--script", script, "--size", "640x360"});
    INFO(r.out << r.err);
    REQUIRE(r.exit_code == 0);
  }
  const std::string rows = slurp(votes);
  CHECK(std::count(rows.begin(), rows.end(), '\n') == 1 + 18);  // header + 3 x 6 votes

  r = lftest::run_lfview({"analyze", votes, "--session", session, "-o", dir + "/report",
                          "--bootstrap", "500", "--no-charts"});
  INFO(r.out << r.err);
  REQUIRE(r.exit_code == 0);
  const std::string report = slurp(dir + "/report/report.md");
  CHECK(report.find("SSP vs SSPB") != std::string::npos);
  CHECK(report.find("SSPB: patch size") != std::string::npos);
  for (const char* name : {"scene-ssp-ps3", "scene-sspb-ps3-ws3", "scene-sspb-ps5-ws7"})
    CHECK_MESSAGE(report.find(name) != std::string::npos, name);
  CHECK(report.find("sspb") != std::string::npos);
  CHECK(report.find("ssp") != std::string::npos);
}
