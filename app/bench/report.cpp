// Bench output: CSV (every run), Markdown (summary per group of same-size
// scenes, then every run) and a time-against-error chart per group.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <map>
#include <sstream>

#include "bench/bench.hpp"
#include "bench/report_parts.hpp"
#include "chart/chart.hpp"
#include "lfview/image/image_io.hpp"
#include "lfview/util/error.hpp"

namespace lfapp::bench {
namespace {

using report::fixed;
using report::num;

std::string slug(const std::string& s) {
  std::string out;
  for (char c : s) out += std::isalnum((unsigned char)c) ? c : '-';
  return out;
}

const char* mode_name(Mode m) {
  return m == Mode::Quick    ? "quick"
         : m == Mode::Stress ? "stress"
         : m == Mode::Speed  ? "speed"
                             : "full";
}

std::string csv(const Report& rep) {
  std::ostringstream s;
  s << "scene,group,algorithm,params,out_width,out_height,scale,repeats,time_median_ms,time_min_ms,"
       "time_max_ms,"
       "spread_pct,peak_mb,psnr_db,ssim,common_scale,psnr_common_db,ssim_common,ref_crop_ms,ref_"
       "scaled_ms,vs_reference,ref_max_diff,floor_read_mb,"
       "floor_write_mb,floor_ms,vs_floor\n";
  for (const Run& r : rep.runs)
    s << r.scene << "," << r.group << "," << r.algorithm << "," << r.params << "," << r.out_width
      << "," << r.out_height << "," << r.scale << "," << r.repeats << ","
      << num(r.time_median_ms, 6) << "," << num(r.time_min_ms, 6) << "," << num(r.time_max_ms, 6)
      << "," << num(r.spread_pct, 4) << "," << num(r.peak_mb, 5) << "," << num(r.psnr, 6) << ","
      << num(r.ssim, 6) << "," << r.common_scale << "," << num(r.psnr_common, 6) << ","
      << num(r.ssim_common, 6) << "," << num(r.ref_crop_ms, 6) << "," << num(r.ref_scaled_ms, 6)
      << "," << num(r.vs_reference, 5) << "," << num(r.ref_max_diff, 4) << ","
      << num(r.floor_read_mb, 5) << "," << num(r.floor_write_mb, 5) << "," << num(r.floor_ms, 5)
      << "," << num(r.vs_floor, 5) << "\n";
  return s.str();
}

// One colour per algorithm (Okabe-Ito, readable by the colour-blind).
std::string algorithm_colour(const std::string& a) {
  if (a == "av") return "#009e73";
  if (a == "ssp") return "#e69f00";
  if (a == "sspb") return "#0072b2";
  if (a == "dm") return "#d55e00";
  return "#cc79a7";
}

// Shorter labels for the chart: Greek letters, the default sigma left out.
std::string chart_label(std::string p) {
  if (p == "-") return "";
  auto replace = [&](const std::string& from, const std::string& to) {
    for (size_t at = p.find(from); at != std::string::npos; at = p.find(from, at + to.size()))
      p.replace(at, from.size(), to);
  };
  replace(" sigma=8", "");
  replace("alpha=", "α=");
  replace("sigma=", "σ=");
  return p;
}

void chart(const std::vector<SummaryRow>& rows, const std::string& group, const std::string& path) {
  chart::XYChart c;
  int scenes = 0;
  for (const SummaryRow& r : rows)
    if (r.group == group) scenes = std::max(scenes, r.scenes);
  c.title = "Time against error, " + group + " micro images, mean over " + std::to_string(scenes) +
            " scene" + (scenes == 1 ? "" : "s");
  c.x_label = "median wall time per rendering (ms, log scale)";
  c.y_label = "PSNR at the common scale M (dB, interior)";
  c.log_x = true;
  std::map<std::string, chart::Series> by_algo;
  std::vector<const SummaryRow*> front;
  for (const SummaryRow& r : rows) {
    if (r.group != group) continue;
    chart::Series& s = by_algo[r.algorithm];
    s.name = r.algorithm;
    s.style = chart::Style::Points;
    s.color = algorithm_colour(r.algorithm);
    s.x.push_back(r.time_ms);
    s.y.push_back(r.psnr_common);
    s.labels.push_back(chart_label(r.params));
    if (r.pareto) front.push_back(&r);
  }
  std::sort(front.begin(), front.end(), [](auto a, auto b) { return a->time_ms < b->time_ms; });
  chart::Series f{"Pareto front", chart::Style::Lines, {}, {}, {}, {}, {}, {}, "#444444"};
  for (const SummaryRow* r : front) f.x.push_back(r->time_ms), f.y.push_back(r->psnr_common);
  c.series.push_back(f);
  for (const std::string& a : lf::algorithm_names())
    if (by_algo.count(a)) c.series.push_back(by_algo[a]);
  chart::save_png(c, path, 1100, 680);
}

void legend(std::ostringstream& md, const Report& rep, const Options& o) {
  md << "- **vs ref**: the reference implementation's time on a crop of " << o.ref_rows << "x"
     << o.ref_cols
     << " micro images, scaled to the full output per output pixel, divided by the fast time (how "
        "many times "
        "faster).\n";
  md << "- **vs floor**: the fast time divided by the time of a plain multi-threaded copy of the "
        "bytes the algorithm must read and write, the fastest of "
     << kFloorCopies << " warm copies (1 = as fast as memory allows).\n";
  md << "- **PSNR / SSIM**: against the all-in-focus ground truth at the rendering's own scale, "
        "one micro-image "
        "cell of margin dropped. SSP/SSPB only match the layer whose patch size they use; AV (one "
        "pixel per micro "
        "image) reproduces its tiny ground truth exactly.\n";
  md << "- **PSNR@M / SSIM@M**: the same after resizing every output (bilinear) to the common "
        "scale M, the "
        "scene's largest patch size, which DM and DB render at: outputs of every size compared "
        "alike. The chart "
        "and the Pareto front use PSNR@M.\n";
  md << "- **peak MB**: " << rep.memory_method << ".\n\n";
}

void every_run(std::ostringstream& md, const Report& rep) {
  md << "## Every run\n\n";
  md << "| scene | group | algorithm | params | output | time ms | spread | peak MB | PSNR dB | "
        "SSIM | PSNR@M | "
        "vs ref | ref diff | vs floor |\n";
  md << "|---|---|---|---|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|\n";
  for (const Run& r : rep.runs)
    md << "| " << r.scene << " | " << r.group << " | " << r.algorithm << " | " << r.params << " | "
       << r.out_width << "x" << r.out_height << " | " << num(r.time_median_ms) << " | "
       << fixed(r.spread_pct, 0) << "% | " << fixed(r.peak_mb, 1) << " | " << fixed(r.psnr, 2)
       << " | " << fixed(r.ssim, 3) << " | " << fixed(r.psnr_common, 2) << " | "
       << fixed(r.vs_reference, 0) << "x | " << num(r.ref_max_diff, 2) << " | "
       << fixed(r.vs_floor, 1) << "x |\n";
}

}  // namespace

std::vector<SummaryRow> summarize_runs(const std::vector<Run>& runs) {
  std::vector<SummaryRow> rows;
  std::map<std::string, size_t> index;
  for (const Run& r : runs) {
    const std::string key = r.group + "|" + r.algorithm + "|" + r.params;
    auto it = index.find(key);
    if (it == index.end()) {
      it = index.emplace(key, rows.size()).first;
      rows.push_back({r.group, r.algorithm, r.params});
    }
    SummaryRow& s = rows[it->second];
    ++s.scenes;
    s.time_ms += r.time_median_ms, s.vs_reference += r.vs_reference, s.vs_floor += r.vs_floor;
    s.psnr += r.psnr, s.ssim += r.ssim, s.peak_mb += r.peak_mb, s.spread_pct += r.spread_pct;
    s.psnr_common += r.psnr_common, s.ssim_common += r.ssim_common;
  }
  for (SummaryRow& s : rows) {
    const double n = s.scenes;
    s.time_ms /= n, s.vs_reference /= n, s.vs_floor /= n, s.psnr /= n, s.ssim /= n, s.peak_mb /= n,
        s.spread_pct /= n;
    s.psnr_common /= n, s.ssim_common /= n;
  }
  for (SummaryRow& s : rows) {
    s.pareto = true;
    for (const SummaryRow& o : rows)
      if (&o != &s && o.group == s.group && o.time_ms <= s.time_ms &&
          o.psnr_common >= s.psnr_common &&
          (o.time_ms < s.time_ms || o.psnr_common > s.psnr_common))
        s.pareto = false;
  }
  return rows;
}

std::string write_report(const Report& rep, const Options& o) {
  std::filesystem::create_directories(o.out_dir);
  lf::save_text_atomically(o.out_dir + "/bench.csv", csv(rep));
  if (!rep.estimates.empty())
    lf::save_text_atomically(o.out_dir + "/bench-estimator.csv", report::estimator_csv(rep));
  const std::vector<SummaryRow> summary = summarize_runs(rep.runs);
  std::vector<std::string> groups;
  for (const SummaryRow& r : summary)
    if (std::find(groups.begin(), groups.end(), r.group) == groups.end()) groups.push_back(r.group);

  std::ostringstream md;
  md << "# lfview bench (" << mode_name(rep.mode) << ")\n\n";
  md << "Machine: " << rep.machine << ". Median of " << rep.repeats
     << " timed runs after one warm-up; total " << fixed(rep.total_seconds, 1) << " s.\n\n";
  if (!rep.runs.empty()) legend(md, rep, o);
  for (const std::string& g : groups) {
    const std::string png = "bench-" + slug(g) + ".png";
    md << "## " << g << " micro images: mean over the scenes\n\n";
    md << "| algorithm | params | time ms | spread | vs ref | vs floor | PSNR dB | SSIM | PSNR@M | "
          "SSIM@M | peak MB "
          "| Pareto |\n";
    md << "|---|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|:-:|\n";
    for (const SummaryRow& r : summary)
      if (r.group == g)
        md << "| " << r.algorithm << " | " << r.params << " | " << num(r.time_ms) << " | "
           << fixed(r.spread_pct, 0) << "% | " << fixed(r.vs_reference, 0) << "x | "
           << fixed(r.vs_floor, 1) << "x | " << fixed(r.psnr, 2) << " | " << fixed(r.ssim, 3)
           << " | " << fixed(r.psnr_common, 2) << " | " << fixed(r.ssim_common, 3) << " | "
           << fixed(r.peak_mb, 1) << " | " << (r.pareto ? "*" : "") << " |\n";
    md << "\n";
    if (o.chart) {
      chart(summary, g, o.out_dir + "/" + png);
      md << "![time against error, " << g << "](" << png << ")\n\n";
    }
  }
  if (rep.has_speed) {
    lf::save_text_atomically(o.out_dir + "/bench-speed.csv", speed_csv(rep.speed));
    md << speed_markdown(rep.speed);
  }
  report::estimator_tables(md, rep, groups);
  if (!rep.designs.empty()) {
    lf::save_text_atomically(o.out_dir + "/bench-designs.csv", designs_csv(rep.designs));
    md << "## Subjective test designs: adaptive against random and full\n\n"
       << designs_markdown(rep.designs) << "\n";
  }
  if (!rep.runs.empty()) every_run(md, rep);
  if (!rep.notes.empty()) {
    md << "\n## Notes\n\n";
    for (const std::string& n : rep.notes) md << "- " << n << "\n";
  }
  lf::save_text_atomically(o.out_dir + "/bench.md", md.str());
  return md.str();
}

}  // namespace lfapp::bench
