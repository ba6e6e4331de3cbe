// `lfview bench --stress`: the sweeps over the numerically risky inputs
// (sigma, alpha, WSP, noise, constant/saturated/16-bit/grey/RGBA images).
#include "bench/probe.hpp"
#include "bench/stress_harness.hpp"
#include "lfview/util/format.hpp"

namespace lfapp::bench {
namespace {

using stress::Row;
using stress::Stress;
using stress::StressScene;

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
  stress::StressSummary sum{size, front, elapsed_ms(t0) / 1000, 0, 0, 0};
  for (const Row& r : st.rows) sum.nan += r.nan, sum.inf += r.inf;
  for (const auto& e : st.estimates) sum.out_of_range += e.out_of_range;
  markdown = stress::write_stress_report(st, sum, o);
  return int(sum.nan + sum.inf + sum.out_of_range);
}

}  // namespace lfapp::bench
