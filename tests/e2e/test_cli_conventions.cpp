// The command line's conventions (issue 16; as tev, f3d, ImageMagick): a
// version flag, a suggestion for a mistyped command, one prefix per message.
#include <doctest/doctest.h>

#include <fstream>
#include <regex>
#include <sstream>

#include "cli/command_names.hpp"
#include "support/run_command.hpp"

TEST_CASE("lfview --version prints the version of CMake's project()") {
  const std::string cmake = lftest::read_text(std::string(LFVIEW_SOURCE_DIR) + "/CMakeLists.txt");
  std::smatch m;
  REQUIRE(std::regex_search(cmake, m, std::regex(R"(project\(lfview VERSION ([0-9.]+))")));
  const auto r = lftest::run_lfview({"--version"});
  CHECK(r.exit_code == 0);
  CHECK(r.out == "lfview " + m[1].str() + "\n");
}

TEST_CASE("an unknown command suggests the nearest one, exit status 2") {
  auto r = lftest::run_lfview({"rendr", "demo", "-o", "x.png"});
  CHECK(r.exit_code == 2);
  CHECK(r.err == "lfview: unknown command 'rendr'; did you mean 'render'?\n");
  r = lftest::run_lfview({"analyse"});
  CHECK(r.err == "lfview: unknown command 'analyse'; did you mean 'analyze'?\n");
  r = lftest::run_lfview({"xyzzy"});
  CHECK(r.exit_code == 2);
  CHECK(r.err.find("lfview: unknown command 'xyzzy'; the commands are info, render,") == 0);
}

TEST_CASE("every message carries one prefix, the command's") {
  const std::string dir = lftest::scratch_dir("cli_prefix");
  auto r = lftest::run_lfview({"render", "demo", "--ps", "3e9", "-o", dir + "/x.png"});
  CHECK(r.err == "lfview render: --ps 3e9: must be an integer 1..65535\n");
  // A command's own "lfview vote: " is not doubled.
  lftest::write_text(dir + "/s.json", "{}");
  r = lftest::run_lfview({"vote", dir + "/s.json"});
  CHECK(r.exit_code == 2);
  CHECK(r.err.rfind("lfview vote: ", 0) == 0);
  CHECK(r.err.find("lfview: ") == std::string::npos);
  CHECK(r.err.find("lfview vote: lfview") == std::string::npos);
}

TEST_CASE("messages carry no library's exception tag") {
  CHECK(lfapp::without_library_tag(
            "s.json: not valid JSON: [json.exception.parse_error.101] parse error at line 1") ==
        "s.json: not valid JSON: parse error at line 1");
  CHECK(lfapp::without_library_tag("[json.exception.out_of_range.406] number overflow") ==
        "number overflow");
  CHECK(lfapp::without_prefix("lfview: lfview vote: no display") == "no display");
  CHECK(lfapp::without_prefix("--ps 3: lfview") == "--ps 3: lfview");
}

TEST_CASE("info FILE without --mi prints the image's size, channels and depth") {
  const std::string dir = lftest::scratch_dir("cli_info_plain");
  REQUIRE(lftest::run_lfview({"render", "demo", "--algo", "ssp", "--ps", "5", "--bits", "16", "-o",
                              dir + "/a.png"})
              .exit_code == 0);
  const auto r = lftest::run_lfview({"info", dir + "/a.png"});
  INFO(r.err);
  CHECK(r.exit_code == 0);
  CHECK(r.out.find("size:        160 x 120 pixels\n") != std::string::npos);
  CHECK(r.out.find("channels:    3\n") != std::string::npos);
  CHECK(r.out.find("bit depth:   16\n") != std::string::npos);
  CHECK(r.out.find("rows x") == std::string::npos);  // no grid without a pitch
  const auto offset = lftest::run_lfview({"info", dir + "/a.png", "--offset", "1,1"});
  CHECK(offset.exit_code == 2);
  CHECK(offset.err == "lfview info: --offset: applies with --mi only (the grid's origin)\n");
}

TEST_CASE("long commands report progress on stderr, and -q silences it") {
  const std::string dir = lftest::scratch_dir("cli_progress");
  auto r = lftest::run_lfview({"synth", "plane", "-o", dir + "/a.png"});
  CHECK(r.exit_code == 0);
  CHECK(r.err.find("lfview synth: lenslet image 1184x888\n") != std::string::npos);
  CHECK(r.err.find("lfview synth: ground truth at scale 9\n") != std::string::npos);
  CHECK(r.err.find("lfview synth: done in ") != std::string::npos);
  r = lftest::run_lfview({"synth", "plane", "-q", "-o", dir + "/b.png"});
  CHECK(r.exit_code == 0);
  CHECK(r.err.empty());
  r = lftest::run_lfview({"depth", "demo", "-o", dir + "/k.csv"});
  CHECK(r.err.find("lfview depth: estimating 24x32 micro images\n") != std::string::npos);
  r = lftest::run_lfview({"depth", "demo", "--quiet", "-o", dir + "/k.csv"});
  CHECK(r.err.empty());
  r = lftest::run_lfview({"render", "demo", "--algo", "db", "-o", dir + "/db.png"});
  CHECK(r.exit_code == 0);
  CHECK(r.err.find("lfview render: rendering db from 24x32 micro images (estimating the disparity "
                   "first)\n") != std::string::npos);
  CHECK(r.err.find("lfview render: writing " + dir + "/db.png\n") != std::string::npos);
  CHECK(r.err.find("lfview render: done in ") != std::string::npos);
  r = lftest::run_lfview({"render", "demo", "-q", "--algo", "db", "-o", dir + "/db.png"});
  CHECK(r.exit_code == 0);
  CHECK(r.err.empty());
  const std::string votes = std::string(LFVIEW_SOURCE_DIR) + "/examples/analysis/votes.csv";
  r = lftest::run_lfview(
      {"analyze", votes, "-o", dir + "/report", "--no-charts", "--bootstrap", "500"});
  CHECK(r.exit_code == 0);
  CHECK(r.err.find("lfview analyze: scaling 528 votes with 500 bootstrap resamples\n") !=
        std::string::npos);
  CHECK(r.err.find("lfview analyze: done in ") != std::string::npos);
  r = lftest::run_lfview(
      {"analyze", votes, "-q", "-o", dir + "/report", "--no-charts", "--bootstrap", "500"});
  CHECK(r.exit_code == 0);
  CHECK(r.err.empty());
  r = lftest::run_lfview({"simulate", "designs", "--seeds", "1"});
  CHECK(r.exit_code == 0);
  CHECK(r.err.find("lfview simulate: 3 designs x 1 seeds at 1 number(s) of trials\n") !=
        std::string::npos);
  CHECK(r.out.rfind("| trials |", 0) == 0);
  r = lftest::run_lfview({"simulate", "designs", "--seeds", "1", "-q"});
  CHECK(r.err.empty());
}

TEST_CASE("batch reports each image on stderr, -q silences it, stdout keeps the summary") {
  const std::string dir = lftest::scratch_dir("cli_progress_batch");
  const std::string plan = std::string(LFVIEW_SOURCE_DIR) + "/examples/tiny-plan.json";
  auto r = lftest::run_lfview({"batch", plan, "-o", dir + "/a"});
  REQUIRE(r.exit_code == 0);
  CHECK(r.err.find("lfview batch: [1/") != std::string::npos);
  CHECK(r.out.find("[1/") == std::string::npos);
  CHECK(r.out.find(" images: ") != std::string::npos);
  r = lftest::run_lfview({"batch", plan, "-q", "-o", dir + "/b"});
  REQUIRE(r.exit_code == 0);
  CHECK(r.err.empty());
}

TEST_CASE("help shows no parser type labels: an option shows its value name or VALUE") {
  const auto r = lftest::run_lfview({"--help-all"});
  REQUIRE(r.exit_code == 0);
  for (const char* label : {" TEXT", " INT", " UINT", " FLOAT", " REQUIRED", "INT:", ":{", " in [",
                            " x 2", "=268435456"}) {
    INFO(std::string(label));
    CHECK(r.out.find(label) == std::string::npos);
  }
  CHECK(r.out.find("--mi P|PxQ ") != std::string::npos);   // a name the project gave
  CHECK(r.out.find("--bits 8|16 ") != std::string::npos);  // without the validator's part
  CHECK(r.out.find("--dead VALUE ... ") != std::string::npos);
  CHECK(r.out.find("-q,--quiet ") != std::string::npos);   // a flag takes none
  CHECK(r.out.find("    FILE    ") != std::string::npos);  // a positional: its name
}
