#pragma once
// Charts as PNG files, drawn by gnuplot (Debian's gnuplot-nox, pngcairo
// terminal), so no pixel of a chart is plotted by hand. Used by `lfview bench`
// (time against error, Pareto front) and `lfview analyze` (winning pairs,
// JOD scales with error bars).
#include <string>
#include <vector>

namespace lfapp::chart {

enum class Style { Points, Lines, LinesPoints, ErrorBars };

struct Series {
  std::string name;  // legend entry; empty = no legend entry
  Style style = Style::Points;
  std::vector<double> x, y;
  std::vector<double> y_error;  // ErrorBars: half-widths (or give y_low/y_high)
  std::vector<double> y_low, y_high;
  std::vector<std::string> labels;  // optional text next to each point
  std::string color;                // optional, e.g. "#0072b2"; empty: gnuplot's next colour
};

struct XYChart {
  std::string title, x_label, y_label;
  bool log_x = false, log_y = false;
  std::vector<std::string> x_tick_labels;  // optional: tick i at x = i
  std::vector<Series> series;
};

// Grouped bars: one group per category, one bar per series in each group.
struct BarChart {
  std::string title, y_label;
  std::vector<std::string> categories;
  std::vector<std::string> series_names;
  std::vector<std::vector<double>> values;  // values[series][category]
};

// Write the chart as a PNG of the given size. Throws lf::InputError when
// gnuplot is missing or fails, or the file cannot be written.
void save_png(const XYChart& chart, const std::string& path, int width = 960, int height = 600);
void save_png(const BarChart& chart, const std::string& path, int width = 960, int height = 600);

// The gnuplot script for a chart (exposed for tests).
std::string gnuplot_script(const XYChart& chart, const std::string& path, int width, int height);
std::string gnuplot_script(const BarChart& chart, const std::string& path, int width, int height);

}  // namespace lfapp::chart
