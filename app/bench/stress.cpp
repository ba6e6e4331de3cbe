// `lfview bench --stress`: the numerically risky inputs. Every output is
// checked for NaN/Inf, scored against the ground truth and compared with the
// reference implementation on a crop.
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <map>
#include <set>
#include <sstream>

#include "bench/bench.hpp"
#include "bench/probe.hpp"
#include "lfview/error.hpp"
#include "lfview/format.hpp"
#include "lfview/image_io.hpp"
#include "lfview/measures.hpp"
#include "lfview/reference.hpp"

namespace lfapp::bench {
namespace {

struct Row {
  std::string sweep, scene, algorithm, params;
  long nan = 0, inf = 0;
  double min = 0, max = 0, psnr = 0, ssim = 0, ref_diff = 0;
  double limit_diff = NAN;  // sigma -> 0: the distance to SSP with the same patch size
};

struct StressScene {
  std::string name;
  lf::synth::Scene scene;
  lf::synth::SynthResult synth;
  std::map<int, lf::ImageF> truth;  // interior per scale
};

class Stress {
 public:
  explicit Stress(const Options& o) : o_(o) {}

  StressScene& scene(const std::string& name, const lf::synth::Scene& s) {
    auto it = scenes_.find(name);
    if (it == scenes_.end())
      it = scenes_.emplace(name, StressScene{name, s, lf::synth::generate(s), {}}).first;
    return it->second;
  }

  // Renders, checks and scores one case; returns false when skipped.
  bool run(const std::string& sweep, StressScene& sc, const lf::RenderSettings& s,
           const std::string& params, const lf::ImageF* limit = nullptr) {
    const std::string algo = lf::algorithm_name(s.algorithm);
    if (unavailable_.count(algo)) return false;
    lf::ImageF out;
    try {
      out = lf::render(sc.synth.lf, s);
    } catch (const lf::InputError& e) {
      if (std::strstr(e.what(), "not implemented")) {
        unavailable_.insert(algo);
        notes.push_back(algo + ": skipped, not implemented in this build");
      } else {
        notes.push_back(sweep + " " + sc.name + " " + algo + " " + params + ": rejected (" +
                        e.what() + ")");
      }
      return false;
    }
    Row r;
    r.sweep = sweep, r.scene = sc.name, r.algorithm = algo, r.params = params;
    r.min = INFINITY, r.max = -INFINITY;
    for (float v : out.pixels) {
      if (std::isnan(v))
        ++r.nan;
      else if (std::isinf(v))
        ++r.inf;
      else
        r.min = std::min(r.min, double(v)), r.max = std::max(r.max, double(v));
    }
    const int S = out.width / sc.scene.cols;
    auto it = sc.truth.find(S);
    if (it == sc.truth.end())
      it = sc.truth.emplace(S, lf::interior(lf::synth::render_all_in_focus(sc.scene, S), S)).first;
    const lf::ImageF inner = lf::interior(out, S);
    r.psnr = lf::psnr(inner, it->second);
    r.ssim = lf::ssim(inner, it->second);
    const lf::LightField crop = crop_light_field(sc.synth.lf, o_.ref_rows, o_.ref_cols);
    r.ref_diff = lf::max_abs_difference(lf::render(crop, s),
                                        lf::render(crop, s, lf::Implementation::Reference));
    if (limit) r.limit_diff = lf::max_abs_difference(out, *limit);
    rows.push_back(r);
    return true;
  }

  // The estimator: accuracy against K_true and agreement with the reference.
  void estimate(const std::string& sweep, StressScene& sc, double alpha) {
    lf::DisparityParams p;
    p.alpha = alpha;
    EstRow e;
    e.sweep = sweep, e.scene = sc.name, e.params = "alpha=" + lf::fmt_num(alpha);
    try {
      const lf::DisparityMap k = lf::estimate_disparity(sc.synth.lf, p);
      const lf::DisparityGeometry geo =
          lf::disparity_geometry(sc.synth.lf, lf::resolve(sc.synth.lf.grid, p));
      for (int v : k.k) e.out_of_range += v < 0 || v > std::max(geo.max_dh, geo.max_dv);
      e.accuracy = lf::patch_size_accuracy(k.k, sc.synth.truth.k, sc.synth.truth.textured);
      const lf::LightField crop = crop_light_field(sc.synth.lf, o_.ref_rows, o_.ref_cols);
      const lf::DisparityMap fast = lf::estimate_disparity(crop, p),
                             ref = lf::reference::estimate_disparity(crop, p);
      size_t equal = 0;
      for (size_t m = 0; m < ref.k.size(); ++m) equal += fast.k[m] == ref.k[m];
      e.ref_agree = double(equal) / ref.k.size();
    } catch (const lf::InputError& err) {
      notes.push_back(sweep + " " + sc.name + " estimator " + e.params + ": rejected (" +
                      err.what() + ")");
      return;
    }
    estimates.push_back(e);
  }

  struct EstRow {
    std::string sweep, scene, params;
    lf::PatchSizeAccuracy accuracy;
    long out_of_range = 0;
    double ref_agree = 0;
  };
  std::vector<Row> rows;
  std::vector<EstRow> estimates;
  std::vector<std::string> notes;

 private:
  const Options& o_;
  std::map<std::string, StressScene> scenes_;
  std::set<std::string> unavailable_;
};

lf::RenderSettings settings(lf::Algorithm a, int patch = 0) {
  lf::RenderSettings s;
  s.algorithm = a;
  s.patch = patch;
  return s;
}

lf::synth::Scene flat(const lf::synth::PresetSize& size, double value, int bits) {
  lf::synth::Scene s = lf::synth::make_preset("plane", size);
  s.layers[0].texture.kind = lf::TextureKind::Constant;
  s.layers[0].texture.tint = {value, value, value};
  s.bits = bits;
  return s;
}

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

int run_stress(const Options& o, std::string& markdown) {
  const auto t0 = Clock::now();
  Stress st(o);
  const lf::synth::PresetSize size = o.stress_size;
  using lf::Algorithm;
  StressScene& two = st.scene("two-planes", lf::synth::make_preset("two-planes", size));
  const int front = lf::synth::preset_patch(size.mi, 0.30);
  const int widest = lf::floor_to_odd(std::min(2.0 * front - 1, size.mi));
  const std::vector<double> sigmas = {1e-6, 1e-3, 0.1, 1, 8, 1e3, 1e6};
  const std::vector<double> alphas = {0, 1e-3, 0.0625, 1, 100, 1e6};

  // sigma: SSPB (two windows) and DB, both axes alike and one axis extreme.
  const lf::ImageF ssp = lf::render(two.synth.lf, settings(Algorithm::SSP, front));
  for (int w : {0, widest})
    for (double sigma : sigmas) {
      lf::RenderSettings s = settings(Algorithm::SSPB, front);
      s.window = w;
      s.sigma_x = s.sigma_y = sigma;
      st.run("sigma", two, s,
             "ps=" + std::to_string(front) + " ws=" + (w ? std::to_string(w) : "def") +
                 " sigma=" + lf::fmt_num(sigma),
             sigma <= 1e-3 ? &ssp : nullptr);
    }
  for (auto [sx, sy] : {std::pair{1e-6, 1e6}, std::pair{1e6, 1e-6}}) {
    lf::RenderSettings s = settings(Algorithm::SSPB, front);
    s.window = widest;
    s.sigma_x = sx, s.sigma_y = sy;
    st.run("sigma", two, s,
           "ps=" + std::to_string(front) + " ws=" + std::to_string(widest) +
               " sigma_x=" + lf::fmt_num(sx) + " sigma_y=" + lf::fmt_num(sy));
  }
  for (double sigma : sigmas) {
    lf::RenderSettings s = settings(Algorithm::DB);
    s.sigma_x = s.sigma_y = sigma;
    st.run("sigma", two, s, "sigma=" + lf::fmt_num(sigma));
  }
  // alpha (estimator, DM, DB) and WSP (DB).
  for (double a : alphas) {
    st.estimate("alpha", two, a);
    for (Algorithm algo : {Algorithm::DM, Algorithm::DB}) {
      lf::RenderSettings s = settings(algo);
      s.alpha = a;
      st.run("alpha", two, s, "alpha=" + lf::fmt_num(a));
    }
  }
  for (double wsp : {1.0, 1.5, 2.0, 3.0, 4.0}) {
    lf::RenderSettings s = settings(Algorithm::DB);
    s.wsp = wsp;
    st.run("wsp", two, s, "wsp=" + lf::fmt_num(wsp));
  }
  // noise: up to 20% of full scale (51 8-bit steps), scored against the clean ground truth.
  const std::vector<Algorithm> every = {Algorithm::AV, Algorithm::SSP, Algorithm::SSPB,
                                        Algorithm::DM, Algorithm::DB};
  for (double pct : {0.0, 1.0, 5.0, 10.0, 20.0}) {
    lf::synth::Scene s = two.scene;
    s.noise = pct / 100 * 255;
    StressScene& sc = st.scene("two-planes noise " + lf::fmt_num(pct) + "%", s);
    st.estimate("noise", sc, 0);
    st.estimate("noise", sc, lf::kDefaultAlpha);
    for (Algorithm a : every)
      st.run("noise", sc, settings(a, front), "noise=" + lf::fmt_num(pct) + "%");
  }
  // images: constant, saturated, clipped, 16-bit, grey and RGBA.
  std::vector<std::pair<std::string, lf::synth::Scene>> images = {
      {"constant grey", flat(size, 0.5, 8)},
      {"saturated white", flat(size, 1.0, 8)},
      {"black", flat(size, 0.0, 8)},
      {"white 16-bit", flat(size, 1.0, 16)}};
  lf::synth::Scene clipped = two.scene;
  for (auto& L : clipped.layers) L.texture.tint = {3, 3, 3};  // most samples saturate at 1
  images.push_back({"clipped", clipped});
  lf::synth::Scene deep = two.scene;
  deep.bits = 16;
  images.push_back({"two-planes 16-bit", deep});
  lf::synth::Scene grey = two.scene;
  grey.channels = 1;
  images.push_back({"two-planes grey", grey});
  lf::synth::Scene rgba = two.scene;
  rgba.channels = 4;
  rgba.bits = 16;
  images.push_back({"two-planes RGBA 16-bit", rgba});
  for (auto& [name, scene] : images) {
    StressScene& sc = st.scene(name, scene);
    st.estimate("images", sc, lf::kDefaultAlpha);
    for (Algorithm a : every) st.run("images", sc, settings(a, front), "default");
    for (double sigma : {1e-6, 1e6}) {
      lf::RenderSettings s = settings(Algorithm::SSPB, front);
      s.window = widest;
      s.sigma_x = s.sigma_y = sigma;
      st.run("images", sc, s, "ws=" + std::to_string(widest) + " sigma=" + lf::fmt_num(sigma));
    }
  }

  long nan = 0, inf = 0, out_of_range = 0;
  for (const Row& r : st.rows) nan += r.nan, inf += r.inf;
  for (const auto& e : st.estimates) out_of_range += e.out_of_range;
  std::filesystem::create_directories(o.out_dir);
  lf::save_text_atomically(o.out_dir + "/stress.csv", csv(st.rows));
  std::ostringstream md;
  md << "# lfview bench --stress\n\n";
  md << "Base scene: two-planes at " << lf::fmt_num(size.mi) << "-pixel MIs, " << size.rows << "x"
     << size.cols << " grid (patch sizes " << lf::synth::preset_patch(size.mi, 0.19) << " and "
     << front << "). " << st.rows.size() << " runs in " << num(elapsed_ms(t0) / 1000, 3)
     << " s.\n\n";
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
  markdown = md.str();
  lf::save_text_atomically(o.out_dir + "/stress.md", markdown);
  return int(nan + inf + out_of_range);
}

}  // namespace lfapp::bench
