// The report of `lfview bench --stress`: stress.csv (every run) and
// stress.md (a table per sweep, the error growth with noise, the estimator).
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <map>
#include <sstream>

#include "bench/stress_harness.hpp"
#include "lfview/image/image_io.hpp"
#include "lfview/util/format.hpp"

namespace lfapp::bench::stress {
namespace {

std::string num(double v, int digits = 4) {
  if (std::isnan(v)) return "-";
  char buf[48];
  std::snprintf(buf, sizeof buf, "%.*g", digits, v);
  return buf;
}

std::string pct(double share) {
  return std::isnan(share) ? "n/a" : num(100 * share, 3) + "%";
}

// The noise sweep as one line per noise level: how the error grows.
void growth_table(std::ostringstream& md, const std::vector<Row>& rows,
                  const std::vector<std::string>& algorithms) {
  std::vector<std::string> levels;
  std::map<std::string, std::map<std::string, double>> psnr;
  for (const Row& r : rows)
    if (r.sweep == "noise") {
      if (!psnr.count(r.params)) levels.push_back(r.params);
      psnr[r.params][r.algorithm] = r.psnr;
    }
  if (levels.empty()) return;
  md << "PSNR (dB) against the clean ground truth as the noise grows (SSP/SSPB at the front "
        "layer's patch size):\n\n";
  md << "| noise |";
  for (const std::string& a : algorithms) md << " " << a << " |";
  md << "\n|---|";
  for (size_t k = 0; k < algorithms.size(); ++k) md << "---:|";
  md << "\n";
  for (const std::string& l : levels) {
    md << "| " << l.substr(l.find('=') + 1) << " |";
    for (const std::string& a : algorithms)
      md << " " << (psnr[l].count(a) ? num(psnr[l][a], 4) : "-") << " |";
    md << "\n";
  }
  md << "\n";
}

std::string csv(const std::vector<Row>& rows) {
  std::ostringstream s;
  s << "sweep,scene,algorithm,params,nan,inf,min,max,psnr_db,ssim,ref_max_diff,limit_diff\n";
  for (const Row& r : rows)
    s << r.sweep << "," << r.scene << "," << r.algorithm << "," << r.params << "," << r.nan << ","
      << r.inf << "," << num(r.min, 6) << "," << num(r.max, 6) << "," << num(r.psnr, 6) << ","
      << num(r.ssim, 6) << "," << num(r.ref_diff, 3) << "," << num(r.limit_diff, 3) << "\n";
  return s.str();
}

void table(std::ostringstream& md, const std::vector<Row>& rows, const std::string& sweep) {
  md << "| scene | algorithm | params | NaN | Inf | min | max | PSNR dB | SSIM | vs reference | "
        "limit |\n";
  md << "|---|---|---|---:|---:|---:|---:|---:|---:|---:|---:|\n";
  for (const Row& r : rows)
    if (r.sweep == sweep)
      md << "| " << r.scene << " | " << r.algorithm << " | " << r.params << " | " << r.nan << " | "
         << r.inf << " | " << num(r.min, 3) << " | " << num(r.max, 3) << " | " << num(r.psnr, 4)
         << " | " << num(r.ssim, 3) << " | " << num(r.ref_diff, 2) << " | " << num(r.limit_diff, 2)
         << " |\n";
  md << "\n";
}

}  // namespace

std::string write_stress_report(const Stress& st, const StressSummary& sum, const Options& o) {
  std::filesystem::create_directories(o.out_dir);
  lf::save_text_atomically(o.out_dir + "/stress.csv", csv(st.rows));
  std::ostringstream md;
  const lf::synth::PresetSize& size = sum.size;
  const int front = sum.front;
  const long nan = sum.nan, inf = sum.inf, out_of_range = sum.out_of_range;
  md << "# lfview bench --stress\n\n";
  md << "Base scene: two-planes at " << lf::fmt_num(size.mi) << "-pixel MIs, " << size.rows << "x"
     << size.cols << " grid (patch sizes " << lf::synth::preset_patch(size.mi, 0.19) << " and "
     << front << "). " << st.rows.size() << " runs in " << num(sum.seconds, 3) << " s.\n\n";
  md << "**NaN: " << nan << ", Inf: " << inf
     << "** (over every output sample of every run). Estimated K "
        "outside 0..largest candidate disparity: "
     << out_of_range << " (over " << st.estimates.size() << " estimates).\n\n";
  md << "PSNR/SSIM against the clean all-in-focus ground truth at the rendering's scale "
        "(interior). "
        "\"vs reference\": max |fast - reference| on a "
     << o.ref_rows << "x" << o.ref_cols
     << " crop. \"limit\": for sigma <= 1e-3, max |SSPB - SSP| with the same patch size (the sigma "
        "-> 0 "
        "limit of spec section 4).\n\n";
  const std::pair<const char*, const char*> sweeps[] = {
      {"sigma", "Sigma 1e-6 .. 1e6"},
      {"alpha", "Alpha 0 .. 1e6"},
      {"wsp", "WSP 1 .. 4"},
      {"noise", "Noise up to 20% of full scale: how the error grows"},
      {"images", "Constant, saturated, 16-bit, grey and RGBA images"}};
  for (auto [key, title] : sweeps) {
    bool any = false;
    for (const Row& r : st.rows) any |= r.sweep == key;
    md << "## " << title << "\n\n";
    if (std::string(key) == "noise") growth_table(md, st.rows, lf::algorithm_names());
    if (any)
      table(md, st.rows, key);
    else
      md << "(no algorithm of this build takes this parameter yet)\n\n";
  }
  if (!st.estimates.empty()) {
    md << "## Estimator: K accuracy against the ground truth\n\n";
    md << "| sweep | scene | params | K exact (textured) | MAE (textured) | K exact (all) | MAE "
          "(all) | K out of "
          "range | fast = reference on crop |\n";
    md << "|---|---|---|---:|---:|---:|---:|---:|---:|\n";
    for (const auto& e : st.estimates)
      md << "| " << e.sweep << " | " << e.scene << " | " << e.params << " | "
         << pct(e.accuracy.exact_textured) << " | " << num(e.accuracy.mae_textured, 3) << " | "
         << pct(e.accuracy.exact_all) << " | " << num(e.accuracy.mae_all, 3) << " | "
         << e.out_of_range << " | " << num(100 * e.ref_agree, 4) << "% |\n";
    md << "\n";
  }
  if (!st.notes.empty()) {
    md << "## Notes\n\n";
    for (const std::string& n : st.notes) md << "- " << n << "\n";
  }
  lf::save_text_atomically(o.out_dir + "/stress.md", md.str());
  return md.str();
}

}  // namespace lfapp::bench::stress
