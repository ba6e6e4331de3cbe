// The estimator's part of the bench report, and the shared number formats.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>

#include "bench/report_parts.hpp"

namespace lfapp::bench::report {
namespace {

std::string pct(double share) {
  return std::isfinite(share) ? fixed(100 * share, 1) + "%" : "n/a";
}

const EstimateRun* find_estimate(const Report& rep, const std::string& scene,
                                 const std::string& params) {
  for (const EstimateRun& e : rep.estimates)
    if (e.scene == scene && e.params == params) return &e;
  return nullptr;
}

const Run* find_run(const Report& rep, const std::string& scene, const std::string& algorithm,
                    const std::string& params) {
  for (const Run& r : rep.runs)
    if (r.scene == scene && r.algorithm == algorithm && r.params == params) return &r;
  return nullptr;
}

// The robust method's skips (docs/robust-estimator.md sections 5-6): each
// variant with one skip off, its time against the method's, and whether its
// map is the method's.
void robust_skip_table(std::ostringstream& md, const Report& rep) {
  bool any = false;
  for (const EstimateRun& e : rep.estimates) any |= e.k_differs >= 0;
  if (!any) return;
  md << "## Robust estimator: what each skip saves, and that the map stays\n\n";
  md << "`robust` is the method as defined (coarse-pass bound, textureless MIs not searched); "
        "`search=full` searches every disparity, `skip=off` searches textureless MIs too. "
        "Saved: the variant's time minus the method's, as a share of the variant's. K differs: MIs "
        "whose K is not the method's (0: the map is unchanged); Ks / Q change: the largest change "
        "of the sub-pixel K and of the confidence.\n\n";
  md << "| scene | variant | method searches | variant searches | textureless MIs | time ms | "
        "method's ms | saved | CPU saved | K differs | Ks change | Q change |\n";
  md << "|---|---|---|---|---:|---:|---:|---:|---:|---:|---:|---:|\n";
  for (const EstimateRun& e : rep.estimates) {
    if (e.k_differs < 0) continue;
    const EstimateRun* base = find_estimate(rep, e.scene, "robust");
    if (!base) continue;
    md << "| " << e.scene << " | " << e.params << " | " << base->search_lo << ".."
       << base->search_hi << " | " << e.search_lo << ".." << e.search_hi << " | "
       << base->textureless << " of " << base->total << " | " << num(e.time_median_ms) << " | "
       << num(base->time_median_ms) << " | " << pct(1 - base->time_median_ms / e.time_median_ms)
       << " | " << pct(1 - base->cpu_ms / e.cpu_ms) << " | " << e.k_differs << " | "
       << num(e.subpixel_change, 2) << " | " << num(e.confidence_change, 2) << " |\n";
  }
  md << "\n";
}

// Issue 15's targets, per scene: robust K exact and sub-pixel on textured MIs
// (>= 99 %), DB from the robust map against DB from the true map (within
// 0.5 dB, at the common scale), run time against the thesis estimator's
// (at most 3x).
void targets_table(std::ostringstream& md, const Report& rep) {
  std::vector<std::string> scenes;
  for (const EstimateRun& e : rep.estimates)
    if (e.params == "robust" && std::find(scenes.begin(), scenes.end(), e.scene) == scenes.end())
      scenes.push_back(e.scene);
  if (scenes.empty()) return;
  md << "## Robust estimator against issue 15's targets\n\n";
  md << "Targets: K exact and sub-pixel within 0.25 on >= 99 % of the textured MIs; DB from the "
        "robust map within 0.5 dB of DB from the true map (the gap in brackets); robust time at "
        "most 3x the thesis's. The thesis estimator beside it: its K exact at alpha 0 / 0.0625, "
        "and DB from its map at alpha 0.0625.\n\n";
  md << "| scene | K exact (textured): robust | thesis alpha=0 / 0.0625 | sub-pixel within 0.25 | "
        "DB wsp=2 robust / K=truth (PSNR@M) | DB wsp=1.5 robust / K=truth | DB wsp=2 from the "
        "thesis map | wall time: robust / thesis alpha=0.0625 | CPU time: robust / thesis |\n";
  md << "|---|---:|---:|---:|---:|---:|---:|---:|---:|\n";
  for (const std::string& sc : scenes) {
    const EstimateRun* r = find_estimate(rep, sc, "robust");
    const EstimateRun* t0 = find_estimate(rep, sc, "alpha=0");
    const EstimateRun* t = find_estimate(rep, sc, "alpha=0.0625");
    md << "| " << sc << " | " << pct(r->exact_textured) << " | "
       << (t0 ? pct(t0->exact_textured) : "-") << " / " << (t ? pct(t->exact_textured) : "-")
       << " | " << pct(r->subpixel_within);
    auto gap = [&](const std::string& map, const char* wsp) {
      const Run* a = find_run(rep, sc, "db", map + " wsp=" + wsp);
      const Run* b = find_run(rep, sc, "db", std::string("K=truth wsp=") + wsp);
      return a && b ? fixed(a->psnr_common, 2) + " / " + fixed(b->psnr_common, 2) + " dB (" +
                          fixed(a->psnr_common - b->psnr_common, 2) + ")"
                    : std::string("-");
    };
    md << " | " << gap("robust", "2") << " | " << gap("robust", "1.5") << " | "
       << gap("alpha=0.0625", "2");
    auto ratio = [&](double a, double b) {
      return t ? fixed(a, 1) + " / " + fixed(b, 1) + " ms = " + fixed(a / b, 2) + "x"
               : std::string("-");
    };
    md << " | " << ratio(r->time_median_ms, t ? t->time_median_ms : 0) << " | "
       << ratio(r->cpu_ms, t ? t->cpu_ms : 0) << " |\n";
  }
  md << "\n";
}

// --region: the central quarter against the whole rendering.
void region_table(std::ostringstream& md, const Report& rep) {
  if (rep.regions.empty()) return;
  md << "## DM and DB: what --region saves, and that its pixels stay\n\n";
  md << "The central quarter of the grid (`--region R,C,H,W`) rendered on its own, against the "
        "whole rendering; byte-equal: its pixels are exactly those of the whole rendering.\n\n";
  md << "| scene | algorithm | params | region | whole ms | region ms | saved | byte-equal |\n";
  md << "|---|---|---|---|---:|---:|---:|:-:|\n";
  for (const RegionRun& r : rep.regions)
    md << "| " << r.scene << " | " << r.algorithm << " | " << r.params << " | " << r.region << " | "
       << num(r.whole_ms) << " | " << num(r.region_ms) << " | " << pct(1 - r.region_ms / r.whole_ms)
       << " | " << (r.byte_equal ? "yes" : "NO") << " |\n";
  md << "\n";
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
       "floor_read_mb,floor_write_mb,floor_ms,vs_floor,subpixel_within_0.25,search_lo,search_hi,"
       "textureless,k_differs,subpixel_change,confidence_change,cpu_median_ms\n";
  for (const EstimateRun& e : rep.estimates)
    s << e.scene << "," << e.group << "," << e.params << "," << e.repeats << ","
      << num(e.time_median_ms, 6) << "," << num(e.time_min_ms, 6) << "," << num(e.time_max_ms, 6)
      << "," << num(e.spread_pct, 4) << "," << num(e.peak_mb, 5) << "," << num(e.exact_textured, 6)
      << "," << num(e.mae_textured, 6) << "," << num(e.exact_all, 6) << "," << num(e.mae_all, 6)
      << "," << e.textured << "," << e.total << "," << num(e.ref_crop_ms, 6) << ","
      << num(e.ref_scaled_ms, 6) << "," << num(e.vs_reference, 5) << "," << num(e.ref_agree, 4)
      << "," << num(e.floor_read_mb, 5) << "," << num(e.floor_write_mb, 5) << ","
      << num(e.floor_ms, 5) << "," << num(e.vs_floor, 5) << "," << num(e.subpixel_within, 6) << ","
      << e.search_lo << "," << e.search_hi << "," << e.textureless << "," << e.k_differs << ","
      << num(e.subpixel_change, 4) << "," << num(e.confidence_change, 4) << "," << num(e.cpu_ms, 6)
      << "\n";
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
        "| K exact (all) | MAE (all) | sub-pixel within 0.25 (textured) |\n";
  md << "|---|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|\n";
  for (const EstimateRun& e : rep.estimates)
    md << "| " << e.scene << " | " << e.params << " | " << num(e.time_median_ms) << " | "
       << fixed(e.spread_pct, 0) << "% | " << fixed(e.vs_reference, 0) << "x | " << pct(e.ref_agree)
       << " | " << fixed(e.vs_floor, 1) << "x | " << pct(e.exact_textured) << " | "
       << num(e.mae_textured) << " | " << pct(e.exact_all) << " | " << num(e.mae_all) << " | "
       << pct(e.subpixel_within) << " |\n";
  md << "\n";
  robust_skip_table(md, rep);
  targets_table(md, rep);
  region_table(md, rep);
}

}  // namespace lfapp::bench::report
