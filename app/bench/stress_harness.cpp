#include "bench/stress_harness.hpp"

#include <cmath>
#include <cstring>

#include "bench/bench.hpp"
#include "lfview/render/reference.hpp"
#include "lfview/util/error.hpp"
#include "lfview/util/format.hpp"

namespace lfapp::bench::stress {

StressScene& Stress::scene(const std::string& name, const lf::synth::Scene& s) {
  auto it = scenes_.find(name);
  if (it == scenes_.end())
    it = scenes_.emplace(name, StressScene{name, s, lf::synth::generate(s), {}}).first;
  return it->second;
}

bool Stress::run(const std::string& sweep, StressScene& sc, const lf::RenderSettings& s,
                 const std::string& params, const lf::ImageF* limit) {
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

void Stress::estimate(const std::string& sweep, StressScene& sc, double alpha) {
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
    notes.push_back(sweep + " " + sc.name + " estimator " + e.params + ": rejected (" + err.what() +
                    ")");
    return;
  }
  estimates.push_back(e);
}

}  // namespace lfapp::bench::stress
