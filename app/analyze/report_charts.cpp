// The charts of the report, drawn by gnuplot through app/chart: winning pairs
// and groups per algorithm (thesis fig. 62, 76, 78), each content's winning
// pairs per parameter value (fig. 70-72, 77) and JOD scales with their 95 %
// confidence intervals.
#include <map>

#include "analyze/report_sections.hpp"
#include "chart/chart.hpp"

namespace lfapp::report {
namespace la = lf::analysis;

namespace {

std::string chart_name(int test, const std::string& what) {
  return "charts/t" + std::to_string(test + 1) + "-" + what + ".png";
}

}  // namespace

std::vector<std::string> class_chart(const ReportInput& in, int test, const std::string& dir) {
  const la::TestTables& t = in.analysis->tests[test];
  const la::TestInfo& info = in.data->tests[test];
  chart::BarChart c;
  c.title = info.title + ": winning pairs and groups";
  c.y_label = "share [%]";
  c.series_names = {"presentations won", "groups won (both orders)"};
  c.values.resize(2);
  const double k = static_cast<double>(t.groups.size());
  for (const auto& cl : t.classes) {
    c.categories.push_back(class_label(cl));
    c.values[0].push_back(cl.share);
    c.values[1].push_back(cl.group_share);
  }
  c.categories.push_back("Draw");
  c.values[0].push_back(t.draws.share);
  c.values[1].push_back(k > 0 ? 100 * t.draw_groups / k : 0);
  c.categories.push_back("Inconclusive");
  c.values[0].push_back(0);
  c.values[1].push_back(k > 0 ? 100 * t.inconclusive_groups / k : 0);
  const std::string name = chart_name(test, "winning-groups");
  chart::save_png(c, dir + "/" + name, 900, 520);
  return {name};
}

std::vector<std::string> parameter_charts(const ReportInput& in, int test, const std::string& dir) {
  const la::TestTables& t = in.analysis->tests[test];
  const la::TestInfo& info = in.data->tests[test];
  // One chart per set of contents averaged together (or all contents when
  // none are): categories are the contents, a bar per level.
  struct Group {
    std::string title;
    std::vector<const la::ContentTables*> contents;
    const la::AverageTable* average = nullptr;
    bool by_label = false;
  };
  std::vector<Group> groups;
  for (const auto& avg : t.averages) {
    Group g{avg.title, {}, &avg, avg.title == "all contents"};
    for (const auto& c : t.contents)
      if (g.by_label || "contents with " + std::to_string(c.images.size()) + " levels" == avg.title)
        g.contents.push_back(&c);
    groups.push_back(g);
  }
  // Contents in no average (a lone size) get a chart of their own.
  for (const auto& c : t.contents) {
    bool covered = false;
    for (const auto& g : groups)
      for (const auto* x : g.contents) covered |= x == &c;
    if (!covered) groups.push_back({in.data->contents[c.content], {&c}, nullptr, true});
  }
  std::vector<std::string> files;
  for (size_t gi = 0; gi < groups.size(); ++gi) {
    const Group& g = groups[gi];
    chart::BarChart c;
    c.title = info.title + ": winning pairs per content (" + g.title + ")";
    c.y_label = "winning pairs [%]";
    const size_t levels = g.contents.front()->images.size();
    c.values.assign(levels, {});
    for (size_t l = 0; l < levels; ++l)
      c.series_names.push_back(g.by_label ? g.contents.front()->images[l].label
                                          : "level " + std::to_string(l + 1));
    for (const auto* ct : g.contents) {
      c.categories.push_back(in.data->contents[ct->content]);
      for (size_t l = 0; l < levels; ++l) {
        // By label: find the image with this label (orders may differ).
        double v = 0;
        if (g.by_label) {
          for (const auto& iw : ct->images)
            if (iw.label == c.series_names[l]) v = iw.share;
        } else {
          v = ct->images[l].share;
        }
        c.values[l].push_back(v);
      }
    }
    if (g.average) {
      c.categories.push_back("average");
      for (size_t l = 0; l < levels && l < g.average->rows.size(); ++l)
        c.values[l].push_back(g.average->rows[l].share);
    }
    const std::string name = chart_name(
        test, groups.size() > 1 ? "winning-pairs-" + std::to_string(gi + 1) : "winning-pairs");
    chart::save_png(c, dir + "/" + name, 1000, 560);
    files.push_back(name);
  }
  return files;
}

std::vector<std::string> jod_chart(const ReportInput& in, int test, const std::string& dir) {
  const la::Analysis& a = *in.analysis;
  chart::XYChart c;
  c.title = in.data->tests[test].title +
            ": quality in JOD (95 % bootstrap CIs; each content has its own mean 0)";
  c.y_label = "JOD";
  int x = 0;
  for (const auto& j : a.jod) {
    const la::Unit& u = a.units[j.unit];
    if (u.test != test) continue;
    if (x > 0) c.x_tick_labels.push_back(""), ++x;  // a gap between units
    chart::Series s;
    const bool small = j.observers < la::kMinBootstrapParticipants;
    s.name = u.name +
             (small ? " (no CI: " + not_available_text(la::kMinBootstrapParticipants) + ")" : "");
    s.style = small ? chart::Style::Points : chart::Style::ErrorBars;
    for (size_t i = 0; i < u.conditions.size(); ++i) {
      s.x.push_back(x++);
      s.y.push_back(j.result.jod[i]);
      s.y_low.push_back(small ? j.result.jod[i] : j.result.low[i]);
      s.y_high.push_back(small ? j.result.jod[i] : j.result.high[i]);
      c.x_tick_labels.push_back(u.conditions[i]);
    }
    c.series.push_back(s);
  }
  if (c.series.empty()) return {};
  const std::string name = chart_name(test, "jod");
  const int width = std::max(900, 40 * static_cast<int>(c.x_tick_labels.size()) + 300);
  chart::save_png(c, dir + "/" + name, width, 600);
  return {name};
}

}  // namespace lfapp::report
