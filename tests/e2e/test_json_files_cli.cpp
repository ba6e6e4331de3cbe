// Session, plan and scene files through the one strict JSON reader, seen from
// the command line: a bad number is one placed line and exit status 2 in
// every command that reads such a file, never "internal error".
#include <doctest/doctest.h>

#include <algorithm>
#include <filesystem>

#include "support/run_command.hpp"

namespace {

void check_one_placed_line(const std::vector<std::string>& args, const std::string& expected) {
  std::string cmdline;
  for (const auto& a : args) cmdline += a + " ";
  INFO("lfview " << cmdline);
  const auto r = lftest::run_lfview(args);
  INFO("stderr: " << r.err);
  CHECK(r.exit_code == 2);
  CHECK(std::count(r.err.begin(), r.err.end(), '\n') == 1);
  CHECK(r.err.find(expected) != std::string::npos);
  CHECK(r.err.find("internal error") == std::string::npos);
  CHECK(r.err.find("json.exception") == std::string::npos);
}

}  // namespace

TEST_CASE("json files: a number that overflows is a placed one-line error in every command") {
  const std::string dir = lftest::scratch_dir("json_overflow");
  const std::string too_large = "seed: the number 1e400 is too large";
  lftest::write_text(
      dir + "/s.json",
      R"({"lfview_session": 1, "name": "x", "seed": 1e400, "images": [], "tests": []})");
  lftest::write_text(dir + "/p.json", R"({"lfview_plan": 1, "name": "x", "seed": 1e400})");
  lftest::write_text(dir + "/scene.json", R"({"seed": 1e400, "layers": [{"patch": 3}]})");
  check_one_placed_line({"vote", dir + "/s.json", "--print-schedule"}, "s.json: " + too_large);
  check_one_placed_line({"analyze", std::string(LFVIEW_SOURCE_DIR) + "/examples/analysis/votes.csv",
                         "--session", dir + "/s.json", "-o", dir + "/analysis"},
                        "s.json: " + too_large);
  check_one_placed_line({"batch", dir + "/p.json", "-o", dir + "/out"}, "p.json: " + too_large);
  check_one_placed_line({"synth", dir + "/scene.json", "-o", dir + "/x.png"},
                        "scene.json: " + too_large);
  CHECK_FALSE(std::filesystem::exists(dir + "/x.png"));
  CHECK_FALSE(std::filesystem::exists(dir + "/analysis"));
}

TEST_CASE("json files: batch refuses a presentation that vote would refuse, before rendering") {
  const std::string dir = lftest::scratch_dir("json_presentation");
  lftest::write_text(dir + "/p.json", R"({
    "lfview_plan": 1, "name": "tiny", "presentation": {"colour": "red"},
    "contents": {"demo": {"demo": {"mi": 15, "rows": 4, "cols": 5}}},
    "tests": [{"id": "t1", "rule": "against", "a": {"algorithm": "av"},
               "b": {"algorithm": "ssp"}, "cases": [{"content": "demo"}]}]})");
  check_one_placed_line({"batch", dir + "/p.json", "-o", dir + "/out"},
                        "p.json: presentation.colour: unknown key (valid: ");
  CHECK_FALSE(std::filesystem::exists(dir + "/out"));
}
