// End-to-end tests of `lfview shot` (the headless viewer) and its comparison
// exit codes, scripts and saving, and of `lfview` without a command.
#include <doctest/doctest.h>

#include <algorithm>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

#include "lfview/image/image_io.hpp"
#include "support/run_command.hpp"

namespace fs = std::filesystem;
using lftest::run_lfview;

TEST_CASE("shot: a missing reference fails with exit 2 and leaves the actual picture") {
  const std::string dir = lftest::scratch_dir("shot_missing");
  const auto r = run_lfview(
      {"shot", "--size", "320x200", "-o", dir + "/a.png", "--reference", dir + "/none.png"});
  CHECK(r.exit_code == 2);
  CHECK(r.err.find("missing") != std::string::npos);
  CHECK(fs::exists(dir + "/a.png"));
}

TEST_CASE("shot: a different picture fails with exit 1, names the worst pixel and writes a diff") {
  const std::string dir = lftest::scratch_dir("shot_differs");
  REQUIRE(run_lfview({"shot", "--size", "320x200", "-o", dir + "/ref.png"}).exit_code == 0);
  const auto same = run_lfview(
      {"shot", "--size", "320x200", "-o", dir + "/same.png", "--reference", dir + "/ref.png"});
  CHECK(same.exit_code == 0);  // deterministic: the same state gives the same picture
  const auto r = run_lfview({"shot", "--size", "320x200", "--ps", "11", "-o", dir + "/b.png",
                             "--reference", dir + "/ref.png"});
  CHECK(r.exit_code == 1);
  CHECK(r.err.find("worst at (") != std::string::npos);
  CHECK(r.err.find("reference ") != std::string::npos);
  CHECK(fs::exists(dir + "/b.png"));
  CHECK(fs::exists(dir + "/b.diff.png"));
}

TEST_CASE("shot: a reference of another size fails with exit 1") {
  const std::string dir = lftest::scratch_dir("shot_size");
  REQUIRE(run_lfview({"shot", "--size", "320x200", "-o", dir + "/ref.png"}).exit_code == 0);
  const auto r = run_lfview(
      {"shot", "--size", "320x240", "-o", dir + "/b.png", "--reference", dir + "/ref.png"});
  CHECK(r.exit_code == 1);
}

TEST_CASE("shot: --update writes the reference") {
  const std::string dir = lftest::scratch_dir("shot_update");
  const auto r = run_lfview({"shot", "--size", "320x200", "-o", dir + "/a.png", "--reference",
                             dir + "/ref.png", "--update"});
  CHECK(r.exit_code == 0);
  CHECK(lf::load_image(dir + "/ref.png").width() == 320);
}

TEST_CASE("shot: out-of-range parameters are refused with the valid range, exit 2") {
  const std::string dir = lftest::scratch_dir("shot_bad");
  auto r = run_lfview({"shot", "--tab", "sspb", "--ps", "8", "-o", dir + "/a.png"});
  CHECK(r.exit_code == 2);
  CHECK(r.err.find("set ps 8: valid here odd values 1..") != std::string::npos);
  r = run_lfview({"shot", "--tab", "ssp", "--ws", "9", "-o", dir + "/a.png"});
  CHECK(r.exit_code == 2);
  CHECK(r.err.find("has no such parameter") != std::string::npos);
  r = run_lfview({"shot", "--tab", "sspb", "--pov", "30,0", "-o", dir + "/a.png"});
  CHECK(r.exit_code == 2);
  CHECK(r.err.find("set pov row 30") != std::string::npos);
  r = run_lfview({"shot", "--do", "frobnicate", "-o", dir + "/a.png"});
  CHECK(r.exit_code == 2);
  CHECK(r.err.find("unknown command 'frobnicate'") != std::string::npos);
  r = run_lfview({"shot", "--tab", "nope", "-o", dir + "/a.png"});
  CHECK(r.exit_code == 2);
  CHECK_FALSE(fs::exists(dir + "/a.png"));
}

TEST_CASE("shot: a script saves the rendering with a JSON sidecar of its parameters") {
  const std::string dir = lftest::scratch_dir("shot_save");
  const auto r = run_lfview({"shot", "--size", "320x200", "--tab", "sspb", "--ps", "9", "--sigma",
                             "3", "--do", "save " + dir + "/r.png", "-o", dir + "/a.png"});
  REQUIRE(r.exit_code == 0);
  const lf::Image im = lf::load_image(dir + "/r.png");
  CHECK(im.width() == 32 * 9);
  CHECK(im.height() == 24 * 9);
  std::ifstream in(dir + "/r.json");
  const nlohmann::json j = nlohmann::json::parse(in);
  CHECK(j["algorithm"] == "sspb");
  CHECK(j["parameters"]["ps"] == 9);
  CHECK(j["parameters"]["ws"] == 13);
  CHECK(j["parameters"]["sigma"][0] == 3.0);
  CHECK(j["source"] == "demo");
}

TEST_CASE("shot: time-change reports the time from a parameter change to the new frame") {
  const std::string dir = lftest::scratch_dir("shot_time");
  const auto r = run_lfview({"shot", "--size", "320x200", "--tab", "ssp", "--do",
                             "time-change ps 9", "-o", dir + "/a.png"});
  REQUIRE(r.exit_code == 0);
  CHECK(r.out.find("time-change ps 9 on SSP: render ") != std::string::npos);
  CHECK(r.out.find("change to frame ") != std::string::npos);
}

TEST_CASE("lfview without a command and without a display prints the help") {
  const char* display = std::getenv("DISPLAY");
  const std::string saved = display ? display : "";
  unsetenv("DISPLAY");
  const char* wayland = std::getenv("WAYLAND_DISPLAY");
  const std::string saved_wl = wayland ? wayland : "";
  unsetenv("WAYLAND_DISPLAY");
  const auto r = run_lfview({});
  if (display) setenv("DISPLAY", saved.c_str(), 1);
  if (wayland) setenv("WAYLAND_DISPLAY", saved_wl.c_str(), 1);
  CHECK(r.exit_code == 0);
  CHECK(r.out.find("Subcommands:") != std::string::npos);
  CHECK(r.out.find("view") != std::string::npos);
}

TEST_CASE("shot: light fields open from files, by option and by the script's open command") {
  const std::string dir = lftest::scratch_dir("shot_open");
  // SSP with PS = the MI size copies every MI whole: the demo's lenslet image itself.
  REQUIRE(run_lfview({"render", "demo", "--algo", "ssp", "--ps", "37", "-o", dir + "/raw.png"})
              .exit_code == 0);
  auto r = run_lfview({"shot", dir + "/raw.png", "--mi", "37", "--tab", "lightfield", "--hover",
                       "450,300", "-o", dir + "/a.png"});
  CHECK(r.exit_code == 0);
  r = run_lfview({"shot", "--do",
                  "open " + dir + "/raw.png 37; tab ssp; set ps 9; save " + dir + "/b.png", "-o",
                  dir + "/c.png"});
  CHECK(r.exit_code == 0);
  CHECK(lf::load_image(dir + "/b.png").width() == 32 * 9);
  // A missing file shows its error in the viewer; using it from a script is an error naming it.
  r = run_lfview({"shot", "--do", "open " + dir + "/none.png 37; set ps 9", "-o", dir + "/d.png"});
  CHECK(r.exit_code == 2);
  CHECK(r.err.find("none.png") != std::string::npos);
  r = run_lfview({"shot", dir + "/raw.png", "-o", dir + "/e.png"});
  CHECK(r.exit_code == 2);
  CHECK(r.err.find("--mi is required") != std::string::npos);
}

TEST_CASE(
    "view without a display is 'platform unavailable' (exit 3), one line that points to shot") {
  const char* display = std::getenv("DISPLAY");
  const std::string saved = display ? display : "";
  unsetenv("DISPLAY");
  const auto r = run_lfview({"view", "--frames", "1"});
  if (display) setenv("DISPLAY", saved.c_str(), 1);
  CHECK(r.exit_code == 3);
  CHECK(r.err.find("lfview view: platform unavailable: no display") == 0);
  CHECK(std::count(r.err.begin(), r.err.end(), '\n') == 1);
  CHECK(r.err.find("lfview shot") != std::string::npos);
}

TEST_CASE("--size: one parser for view, shot and vote, each with its range, one message") {
  const std::string dir = lftest::scratch_dir("size_parser");
  for (const auto& args :
       {std::vector<std::string>{"shot", "--size", "10x10", "-o", dir + "/a.png"},
        std::vector<std::string>{"shot", "--size", "3e9x200", "-o", dir + "/a.png"},
        std::vector<std::string>{"view", "--size", "100x100"}}) {
    const auto r = run_lfview(args);
    CHECK(r.exit_code == 2);
    CHECK(r.err.find("--size " + args[2] + ": expected WxH, W ") != std::string::npos);
  }
}

TEST_CASE("shot: the Depth tab shows the robust method's confidence on request") {
  const std::string dir = lftest::scratch_dir("shot_confidence");
  auto save = [&](const std::string& script, const std::string& name) {
    const auto r = run_lfview({"shot", "--size", "320x200", "--tab", "depth", "--do",
                               script + "; save " + dir + "/" + name, "-o", dir + "/a.png"});
    REQUIRE(r.exit_code == 0);
    return lf::load_image(dir + "/" + name);
  };
  const lf::Image depth = save("set method robust", "k.png");
  const lf::Image conf = save("set method robust; confidence on", "q.png");
  const lf::Image thesis = save("confidence on", "t.png");
  REQUIRE(conf.width() == 32);
  REQUIRE(conf.height() == 24);
  CHECK(std::memcmp(depth.data8(), conf.data8(), conf.byte_size()) != 0);
  int gray = 0, lit = 0;
  for (size_t q = 0; q < conf.byte_size(); q += 3) {
    gray += conf.data8()[q] == conf.data8()[q + 1] && conf.data8()[q] == conf.data8()[q + 2];
    lit += conf.data8()[q] > 0;
  }
  CHECK(gray == 32 * 24);  // a gray picture, not the colour map
  CHECK(lit > 0);
  for (size_t q = 0; q < thesis.byte_size(); ++q) CHECK(thesis.data8()[q] == 0);  // no confidence
  std::ifstream in(dir + "/q.json");
  const nlohmann::json j = nlohmann::json::parse(in);
  CHECK(j["parameters"]["method"] == "robust");
  CHECK(j["parameters"]["block"] == 5);  // switching takes the robust default (MI/6 of 37 px)
}

TEST_CASE("shot --do key: the viewer reads the kiosk's spellings of the one key table") {
  const std::string dir = lftest::scratch_dir("shot_key_names");
  REQUIRE(run_lfview({"shot", "--size", "320x200", "-o", dir + "/plain.png"}).exit_code == 0);
  REQUIRE(run_lfview({"shot", "--size", "320x200", "--fullscreen", "on", "-o", dir + "/full.png"})
              .exit_code == 0);
  // F11 goes full screen, Escape leaves it: "Escape" and "F11" as the kiosk spells them.
  const auto into = run_lfview({"shot", "--size", "320x200", "--do", "key F11", "-o",
                                dir + "/into.png", "--reference", dir + "/full.png"});
  CHECK(into.exit_code == 0);
  const auto back = run_lfview({"shot", "--size", "320x200", "--do", "key F11; key Escape", "-o",
                                dir + "/back.png", "--reference", dir + "/plain.png"});
  CHECK(back.exit_code == 0);
  const auto bad = lftest::run_lfview_expecting_one_line_error(
      {"shot", "--do", "key Hyper+Q", "-o", dir + "/bad.png"});
  CHECK(bad.err.find("key 'Hyper+Q': valid a-z, 0-9, F1-F12, Enter") != std::string::npos);
}
