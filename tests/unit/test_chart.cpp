// Charts are drawn by gnuplot; these tests check the script and the PNG.
#include <doctest/doctest.h>

#include <filesystem>

#include "chart/chart.hpp"
#include "lfview/image_io.hpp"
#include "support/run_command.hpp"

using namespace lfapp::chart;

TEST_CASE("chart: XY script quotes labels and carries every point") {
  XYChart c;
  c.title = "time \"vs\" error";
  c.series.push_back({"SSP", Style::Points, {1, 2}, {30, 31}, {}, {}, {}, {"ps 7", "ps 9"}, ""});
  const std::string s = gnuplot_script(c, "/tmp/x.png", 640, 480);
  CHECK(s.find("\"time \\\"vs\\\" error\"") != std::string::npos);
  CHECK(s.find("1 30 30 30 \"ps 7\"") != std::string::npos);
  CHECK(s.find("2 31 31 31 \"ps 9\"") != std::string::npos);
  CHECK(s.find("with labels") != std::string::npos);
  c.series[0].color = "#0072b2";
  CHECK(gnuplot_script(c, "/tmp/x.png", 640, 480).find("lc rgb \"#0072b2\"") != std::string::npos);
}

TEST_CASE("chart: error bars and bars render to a PNG of the asked size") {
  const std::string dir = lftest::scratch_dir("chart");
  XYChart c;
  c.series.push_back({"JOD", Style::ErrorBars, {0, 1, 2}, {0, 0.5, 1.2}, {0.1, 0.2, 0.3}, {}, {}, {}, ""});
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
