#include "chart/chart.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <sstream>
#include <vector>

#include "lfview/util/atomic_file.hpp"
#include "lfview/util/error.hpp"

namespace lfapp::chart {
namespace {

// Every string reaches gnuplot as single-quoted literals: gnuplot does no
// backquote (shell command) substitution, macro (@) expansion or backslash
// processing inside single quotes. A quote inside is joined on as "'" (a
// double-quoted string holding nothing but the quote): gnuplot 5.4's tokenizer
// mis-reads doubled quotes that touch ('a''''b'). Control characters (a
// newline would end the command) become spaces. Enhanced text is off
// (terminal option noenhanced), so '_' and '^' are drawn as written.
std::string quoted(const std::string& s) {
  std::string out = "'";
  for (char c : s) {
    const auto u = static_cast<unsigned char>(c);
    if (u < 0x20 || u == 0x7f)
      out += ' ';
    else if (c == '\'')
      out += "'.\"'\".'";
    else
      out += c;
  }
  return out + "'";
}

// A label inside an inline data block: data, never code (gnuplot substitutes
// nothing in data lines), in double quotes, which data lines understand; a
// double quote in the label becomes a single one, control characters spaces.
std::string data_label(const std::string& s) {
  std::string out = "\"";
  for (char c : s) {
    const auto u = static_cast<unsigned char>(c);
    out += (u < 0x20 || u == 0x7f) ? ' ' : c == '"' ? '\'' : c;
  }
  return out + "\"";
}

std::string number(double v) {
  if (!std::isfinite(v)) return "NaN";  // gnuplot skips NaN points
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.9g", v);
  return buf;
}

// A title that does not fit the chart's width is broken at spaces into lines
// (gnuplot centres a long title and clips it at the left): single-quoted
// pieces joined by a double-quoted newline, so no piece is ever interpreted.
std::string wrapped_title(const std::string& title, int width) {
  const size_t per_line =
      std::max<size_t>(20, static_cast<size_t>(width) / 8);  // sans 11: about 7 px a glyph
  std::vector<std::string> lines{""};
  std::istringstream words(title);
  for (std::string w; words >> w;) {
    if (!lines.back().empty() && lines.back().size() + 1 + w.size() > per_line)
      lines.emplace_back();
    lines.back() += (lines.back().empty() ? "" : " ") + w;
  }
  std::string out;
  for (size_t i = 0; i < lines.size(); ++i) {
    const std::string& line = lines[i];
    out += (i ? ".\"\\n\"." : "") + quoted(line);
  }
  return out;
}

void preamble(std::ostringstream& s, const std::string& path, int w, int h,
              const std::string& title) {
  s << "set terminal pngcairo size " << w << "," << h
    << " noenhanced font 'sans,11' background '#ffffff'\n";
  s << "set output " << quoted(path) << "\n";
  s << "set encoding utf8\n";
  if (!title.empty()) s << "set title " << wrapped_title(title, w) << "\n";
  s << "set grid lc rgb '#dddddd'\nset key outside right top box opaque\n";
}

void run_gnuplot(const std::string& script, const std::string& path) {
  // gnuplot opens its output by name: it draws into a private folder (mode
  // 0700, nobody can plant a link there) and the chart is renamed into place
  // on success, so there is never a partial chart.
  lf::PrivateTempDir tmp(path);
  std::string body = script;
  const std::string marker = "set output " + quoted(path);
  body.replace(body.find(marker), marker.size(), "set output " + quoted(tmp.file()));
  // gnuplot's messages (warnings such as "empty y range" included) go to a
  // log in the private folder, never to the terminal; a failure quotes it.
  const std::string log = tmp.file() + ".log";
  std::string shell_log = "'";
  for (char c : log) shell_log += c == '\'' ? std::string("'\\''") : std::string(1, c);
  shell_log += "'";
  FILE* pipe = popen(("gnuplot >" + shell_log + " 2>&1").c_str(), "w");
  if (!pipe)
    throw lf::InputError("cannot run gnuplot to draw '" + path +
                         "' (install gnuplot-nox: scripts/setup.sh)");
  std::fwrite(body.data(), 1, body.size(), pipe);
  if (pclose(pipe) != 0) {
    std::string first_line;
    if (FILE* f = std::fopen(log.c_str(), "r")) {
      char buf[512];
      if (std::fgets(buf, sizeof buf, f)) first_line = buf;
      std::fclose(f);
    }
    while (!first_line.empty() && (first_line.back() == '\n' || first_line.back() == '\r'))
      first_line.pop_back();
    throw lf::InputError("gnuplot failed to draw '" + path + "'" +
                         (first_line.empty() ? "" : ": " + first_line) +
                         " (is gnuplot-nox installed? scripts/setup.sh)");
  }
  std::remove(log.c_str());
  tmp.publish();
}

}  // namespace

std::string gnuplot_script(const XYChart& c, const std::string& path, int w, int h) {
  std::ostringstream s;
  preamble(s, path, w, h, c.title);
  s << "set xlabel " << quoted(c.x_label) << "\nset ylabel " << quoted(c.y_label) << "\n";
  if (c.log_x) s << "set logscale x\n";
  if (c.log_y) s << "set logscale y\n";
  if (!c.x_tick_labels.empty()) {
    s << "set xtics (";
    for (size_t i = 0; i < c.x_tick_labels.size(); ++i)
      s << (i ? ", " : "") << quoted(c.x_tick_labels[i]) << " " << i;
    s << ") rotate by -30\nset xrange [-0.5:" << c.x_tick_labels.size() - 0.5 << "]\n";
  }
  // Room on the right and at the top for the text next to the points.
  bool labelled = false;
  for (const Series& sr : c.series) labelled |= !sr.labels.empty();
  if (labelled) s << "set offsets graph 0, graph 0.15, graph 0.06, graph 0.03\n";
  // Inline data blocks, one per series: x y low high "label".
  for (size_t k = 0; k < c.series.size(); ++k) {
    const Series& sr = c.series[k];
    s << "$d" << k << " << EOD\n";
    for (size_t i = 0; i < sr.x.size(); ++i) {
      double lo = sr.y[i], hi = sr.y[i];
      if (i < sr.y_error.size()) lo = sr.y[i] - sr.y_error[i], hi = sr.y[i] + sr.y_error[i];
      if (i < sr.y_low.size()) lo = sr.y_low[i];
      if (i < sr.y_high.size()) hi = sr.y_high[i];
      s << number(sr.x[i]) << " " << number(sr.y[i]) << " " << number(lo) << " " << number(hi)
        << " " << data_label(i < sr.labels.size() ? sr.labels[i] : "") << "\n";
    }
    s << "EOD\n";
  }
  s << "plot ";
  bool first = true;
  for (size_t k = 0; k < c.series.size(); ++k) {
    const Series& sr = c.series[k];
    const std::string title = sr.name.empty() ? "notitle" : "title " + quoted(sr.name);
    const std::string data = "$d" + std::to_string(k);
    const std::string colour = sr.color.empty() ? "" : "lc rgb " + quoted(sr.color) + " ";
    s << (first ? "" : ", \\\n     ");
    first = false;
    switch (sr.style) {
      case Style::Points:
        s << data << " using 1:2 with points pt 7 ps 1.3 " << colour << title;
        break;
      case Style::Lines:
        s << data << " using 1:2 with lines lw 2 " << colour << title;
        break;
      case Style::LinesPoints:
        s << data << " using 1:2 with linespoints pt 7 lw 2 " << colour << title;
        break;
      case Style::ErrorBars:
        s << data << " using 1:2:3:4 with yerrorbars pt 7 ps 1.2 lw 1.5 " << colour << title;
        break;
    }
    // Labels in dark grey, whatever the series colour.
    if (!sr.labels.empty())
      s << ", \\\n     " << data
        << " using 1:2:5 with labels offset 0.8,0.6 left font 'sans,8' tc rgb '#333333' notitle";
  }
  s << "\n";
  return s.str();
}

std::string gnuplot_script(const BarChart& c, const std::string& path, int w, int h) {
  std::ostringstream s;
  preamble(s, path, w, h, c.title);
  s << "set ylabel " << quoted(c.y_label) << "\n";
  s << "set style data histogram\nset style histogram clustered gap 1\nset style fill solid 0.85 "
       "border -1\n";
  s << "set boxwidth 0.9\nset yrange [0:*]\nset xtics rotate by -30\n";
  s << "$bars << EOD\n";
  for (size_t i = 0; i < c.categories.size(); ++i) {
    s << data_label(c.categories[i]);
    for (const auto& v : c.values) s << " " << number(i < v.size() ? v[i] : NAN);
    s << "\n";
  }
  s << "EOD\nplot ";
  for (size_t k = 0; k < c.values.size(); ++k)
    s << (k ? ", " : "") << "$bars using " << k + 2 << (k == 0 ? ":xtic(1)" : "") << " title "
      << quoted(k < c.series_names.size() ? c.series_names[k] : "");
  s << "\n";
  return s.str();
}

void save_png(const XYChart& chart, const std::string& path, int width, int height) {
  run_gnuplot(gnuplot_script(chart, path, width, height), path);
}

void save_png(const BarChart& chart, const std::string& path, int width, int height) {
  run_gnuplot(gnuplot_script(chart, path, width, height), path);
}

}  // namespace lfapp::chart
