// The estimator's part of the bench report, and the shared number formats.
#include <cmath>
#include <cstdio>
#include <map>

#include "bench/report_parts.hpp"

namespace lfapp::bench::report {
namespace {

std::string pct(double share) {
  return std::isfinite(share) ? fixed(100 * share, 1) + "%" : "n/a";
}

}  // namespace

std::string num(double v, int digits) {
  if (!std::isfinite(v)) return std::isnan(v) ? "nan" : (v > 0 ? "inf" : "-inf");
  char buf[48];
  std::snprintf(buf, sizeof buf, "%.*g", digits, v);
  return buf;
}

std::string fixed(double v, int decimals) {
  if (!std::isfinite(v)) return num(v);
  char buf[48];
  std::snprintf(buf, sizeof buf, "%.*f", decimals, v);
  return buf;
}

std::string estimator_csv(const Report& rep) {
  std::ostringstream s;
  s << "scene,group,params,repeats,time_median_ms,time_min_ms,time_max_ms,spread_pct,peak_mb,k_"
       "exact_textured,"
       "k_mae_textured,k_exact_all,k_mae_all,textured_mis,mis,ref_crop_ms,ref_scaled_ms,vs_"
       "reference,ref_agree,"
       "floor_read_mb,floor_write_mb,floor_ms,vs_floor\n";
  for (const EstimateRun& e : rep.estimates)
    s << e.scene << "," << e.group << "," << e.params << "," << e.repeats << ","
      << num(e.time_median_ms, 6) << "," << num(e.time_min_ms, 6) << "," << num(e.time_max_ms, 6)
      << "," << num(e.spread_pct, 4) << "," << num(e.peak_mb, 5) << "," << num(e.exact_textured, 6)
      << "," << num(e.mae_textured, 6) << "," << num(e.exact_all, 6) << "," << num(e.mae_all, 6)
      << "," << e.textured << "," << e.total << "," << num(e.ref_crop_ms, 6) << ","
      << num(e.ref_scaled_ms, 6) << "," << num(e.vs_reference, 5) << "," << num(e.ref_agree, 4)
      << "," << num(e.floor_read_mb, 5) << "," << num(e.floor_write_mb, 5) << ","
      << num(e.floor_ms, 5) << "," << num(e.vs_floor, 5) << "\n";
  return s.str();
}

void estimator_tables(std::ostringstream& md, const Report& rep,
                      const std::vector<std::string>& groups) {
  if (rep.estimates.empty()) return;
  md << "## Estimator (patch-size map): mean over the scenes\n\n";
  md << "K exact: share of micro images with K == K_true; MAE: mean |K - K_true|; over the MIs "
        "whose reference "
        "block is textured, and over all. vs ref: the reference estimator on the crop, scaled per "
        "micro image. "
        "DM and DB rows below render from these maps (their time excludes the estimate), or from "
        "the true map "
        "(K=truth: the rendering's own error).\n\n";
  md << "| group | params | time ms | spread | vs ref | vs floor | K exact (textured) | MAE "
        "(textured) | K exact (all) "
        "| MAE (all) | peak MB |\n";
  md << "|---|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|\n";
  for (const std::string& g : groups) {
    std::map<std::string, std::vector<const EstimateRun*>> by_params;
    std::vector<std::string> order;
    for (const EstimateRun& e : rep.estimates)
      if (e.group == g) {
        if (!by_params.count(e.params)) order.push_back(e.params);
        by_params[e.params].push_back(&e);
      }
    for (const std::string& p : order) {
      const auto& v = by_params[p];
      double t = 0, sp = 0, vr = 0, vf = 0, et = 0, mt = 0, ea = 0, ma = 0, pk = 0;
      int nt = 0;
      for (const EstimateRun* e : v) {
        t += e->time_median_ms, sp += e->spread_pct, vr += e->vs_reference, vf += e->vs_floor;
        ea += e->exact_all, ma += e->mae_all, pk += e->peak_mb;
        if (e->textured) et += e->exact_textured, mt += e->mae_textured, ++nt;
      }
      const double n = v.size();
      md << "| " << g << " | " << p << " | " << num(t / n) << " | " << fixed(sp / n, 0) << "% | "
         << fixed(vr / n, 0) << "x | " << fixed(vf / n, 1) << "x | " << pct(nt ? et / nt : NAN)
         << " | " << (nt ? fixed(mt / nt, 3) : "n/a") << " | " << pct(ea / n) << " | "
         << fixed(ma / n, 3) << " | " << fixed(pk / n, 1) << " |\n";
    }
  }
  md << "\n| scene | params | time ms | spread | vs ref | ref agree | vs floor | K exact "
        "(textured) | MAE (textured) "
        "| K exact (all) | MAE (all) |\n";
  md << "|---|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|\n";
  for (const EstimateRun& e : rep.estimates)
    md << "| " << e.scene << " | " << e.params << " | " << num(e.time_median_ms) << " | "
       << fixed(e.spread_pct, 0) << "% | " << fixed(e.vs_reference, 0) << "x | " << pct(e.ref_agree)
       << " | " << fixed(e.vs_floor, 1) << "x | " << pct(e.exact_textured) << " | "
       << num(e.mae_textured) << " | " << pct(e.exact_all) << " | " << num(e.mae_all) << " |\n";
  md << "\n";
}

}  // namespace lfapp::bench::report
