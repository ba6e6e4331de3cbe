// Charts are drawn by gnuplot; these tests check the script and the PNG.
#include <doctest/doctest.h>
#include <unistd.h>

#include <filesystem>
#include <sstream>

#include "chart/chart.hpp"
#include "lfview/image/image_io.hpp"
#include "support/run_command.hpp"

using namespace lfapp::chart;

TEST_CASE("chart: XY script quotes labels and carries every point") {
  XYChart c;
  c.title = "time \"vs\" error";
  c.series.push_back({"SSP", Style::Points, {1, 2}, {30, 31}, {}, {}, {}, {"ps 7", "ps 9"}, ""});
  const std::string s = gnuplot_script(c, "/tmp/x.png", 640, 480);
  CHECK(s.find("'time \"vs\" error'") != std::string::npos);
  CHECK(s.find("1 30 30 30 \"ps 7\"") != std::string::npos);
  CHECK(s.find("2 31 31 31 \"ps 9\"") != std::string::npos);
  CHECK(s.find("with labels") != std::string::npos);
  c.series[0].color = "#0072b2";
  CHECK(gnuplot_script(c, "/tmp/x.png", 640, 480).find("lc rgb '#0072b2'") != std::string::npos);
}

TEST_CASE("chart: error bars and bars render to a PNG of the asked size") {
  const std::string dir = lftest::scratch_dir("chart");
  XYChart c;
  c.series.push_back(
      {"JOD", Style::ErrorBars, {0, 1, 2}, {0, 0.5, 1.2}, {0.1, 0.2, 0.3}, {}, {}, {}, ""});
  c.x_tick_labels = {"a", "b", "c"};
  save_png(c, dir + "/xy.png", 400, 300);
  lf::Image xy = lf::load_image(dir + "/xy.png");
  CHECK(xy.width() == 400);
  CHECK(xy.height() == 300);

  BarChart b{"wins", "pairs", {"t1", "t2"}, {"SSP", "SSPB"}, {{1, 2}, {3, 4.5}}};
  save_png(b, dir + "/bars.png", 500, 320);
  lf::Image bars = lf::load_image(dir + "/bars.png");
  CHECK(bars.width() == 500);
  // Not blank: a drawn chart has many distinct colours.
  int dark = 0;
  for (int y = 0; y < bars.height(); ++y)
    for (int x = 0; x < bars.width(); ++x) dark += bars.get(x, y, 0) < 0.5;
  CHECK(dark > 500);
  CHECK_FALSE(std::filesystem::exists(dir + "/missing-dir/x.png"));
  CHECK_THROWS(save_png(b, dir + "/missing-dir/x.png", 100, 100));
}

namespace {

// True when no double-quoted string of the script's commands (data blocks
// aside: gnuplot substitutes nothing in data) holds a backquote.
bool no_backquote_in_double_quotes(const std::string& script) {
  std::istringstream in(script);
  std::string line;
  bool data = false;
  while (std::getline(in, line)) {
    if (data) {
      data = line != "EOD";
      continue;
    }
    if (line.find("<< EOD") != std::string::npos) data = true;
    bool single = false;
    for (size_t i = 0; i < line.size(); ++i) {
      if (line[i] == '\'') single = !single;
      if (single || line[i] != '"') continue;
      const size_t end = line.find('"', i + 1);
      if (line.substr(i, end - i).find('`') != std::string::npos) return false;
      i = end;
    }
  }
  return true;
}

}  // namespace

// Security: gnuplot runs `...` inside double quotes as a shell command, so
// every string must reach it single-quoted or as data.
TEST_CASE("chart: titles, labels and paths with backquotes run no command") {
  const std::string dir = lftest::scratch_dir("chart-inject");
  const std::string victim = dir + "/PWNED";
  const std::string cmd = "`touch$IFS" + victim + "`";
  XYChart c;
  c.title = "x" + cmd + " it''s \"q\" @x $d0 \\ \nEOD\n" + cmd;
  c.x_label = cmd;
  c.y_label = "'" + cmd + "'";
  c.x_tick_labels = {cmd, "scene_ssp"};
  c.series.push_back({cmd, Style::Points, {0, 1}, {1, 2}, {}, {}, {}, {cmd, "EOD"}, ""});
  const std::string s = gnuplot_script(c, dir + "/xy.png", 300, 200);
  CHECK(s.find("noenhanced") != std::string::npos);  // scene_ssp is not drawn with a subscript
  CHECK(no_backquote_in_double_quotes(s));           // commands see them single-quoted...
  CHECK(s.find("'`touch") != std::string::npos);     // ...(data blocks hold them as data)
  save_png(c, dir + "/xy.png", 300, 200);
  BarChart b{cmd, cmd, {cmd, "b"}, {cmd, "s2"}, {{1, 2}, {3, 4}}};
  save_png(b, dir + "/bars.png", 300, 200);
  // The output path itself carries a backquote too.
  std::filesystem::create_directories(dir + "/a" + cmd);
  save_png(b, dir + "/a" + cmd + "/b.png", 200, 100);
  CHECK(std::filesystem::exists(dir + "/xy.png"));
  CHECK(std::filesystem::exists(dir + "/a" + cmd + "/b.png"));
  CHECK_FALSE(std::filesystem::exists(victim));
}

TEST_CASE("chart: a link planted in the output folder is not followed") {
  const std::string dir = lftest::scratch_dir("chart-link");
  const std::string victim = dir + "/victim.txt";
  lftest::write_text(victim, "keep");
  // The names the old code used for its temporary, and the target itself.
  for (const std::string& name :
       {"c.png.tmp-" + std::to_string(getpid()) + ".png", std::string(".c.png.tmp")})
    std::filesystem::create_symlink(victim, dir + "/" + name);
  BarChart b{"t", "y", {"a"}, {"s"}, {{1}}};
  save_png(b, dir + "/c.png", 200, 100);
  CHECK(lftest::read_text(victim) == "keep");
  CHECK(std::filesystem::is_regular_file(std::filesystem::symlink_status(dir + "/c.png")));
  int leftovers = 0;
  for (const auto& e : std::filesystem::directory_iterator(dir))
    leftovers += e.path().filename().string().find(".c.png.tmp-") == 0;
  CHECK(leftovers == 0);
}

TEST_CASE("chart: a long title is broken into lines instead of clipped") {
  BarChart b;
  b.title =
      "DM vs DB over alpha and wsp for every content of the thesis test 6: winning pairs per "
      "content "
      "(contents with 3 levels)";
  b.categories = {"a"};
  b.series_names = {"x"};
  b.values = {{1}};
  const std::string s = gnuplot_script(b, "/tmp/x.png", 640, 400);
  const size_t at = s.find("set title ");
  REQUIRE(at != std::string::npos);
  const std::string line = s.substr(at, s.find('\n', at) - at);
  CHECK(line.find(".\"\\n\".") != std::string::npos);  // joined by a newline
  CHECK(line.find("'DM vs DB over alpha") != std::string::npos);
  BarChart shortish = b;
  shortish.title = "SSP vs SSPB";
  CHECK(gnuplot_script(shortish, "/tmp/x.png", 640, 400).find("set title 'SSP vs SSPB'\n") !=
        std::string::npos);
}

TEST_CASE("chart: gnuplot's warnings (empty y range) do not reach the terminal") {
  const std::string dir = lftest::scratch_dir("chart-quiet");
  BarChart b{"all zero", "pairs", {"scene_ssp", "scene_sspb"}, {"level_1"}, {{0, 0}}};
  const std::string log = dir + "/terminal.txt";
  std::fflush(stdout);
  std::fflush(stderr);
  const int out = dup(1), err = dup(2);
  FILE* f = std::fopen(log.c_str(), "w");
  REQUIRE(f);
  dup2(fileno(f), 1);
  dup2(fileno(f), 2);
  save_png(b, dir + "/zero.png", 400, 300);
  std::fflush(stdout);
  std::fflush(stderr);
  dup2(out, 1);
  dup2(err, 2);
  close(out);
  close(err);
  std::fclose(f);
  CHECK(std::filesystem::exists(dir + "/zero.png"));
  CHECK(std::filesystem::file_size(log) == 0);
  // Enhanced text is off: underscores are drawn as written, not as subscripts.
  CHECK(gnuplot_script(b, dir + "/zero.png", 400, 300).find("noenhanced") != std::string::npos);
  CHECK(gnuplot_script(b, dir + "/zero.png", 400, 300).find("\"scene_ssp\"") != std::string::npos);
}
