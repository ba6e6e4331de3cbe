#include <algorithm>

#include "bench/bench.hpp"
#include "lfview/util/format.hpp"

namespace lfapp::bench {
namespace {

bool wanted(const std::vector<lf::Algorithm>& algorithms, lf::Algorithm a) {
  return algorithms.empty() ||
         std::find(algorithms.begin(), algorithms.end(), a) != algorithms.end();
}

Case make(lf::Algorithm a, std::string params) {
  Case c;
  c.settings.algorithm = a;
  c.params = std::move(params);
  return c;
}

}  // namespace

std::string EstimatorSetting::label() const {
  if (method != lf::DisparityMethod::Robust) return "alpha=" + lf::fmt_num(alpha);
  return std::string("robust") + (search == lf::DisparitySearch::Full ? " search=full" : "") +
         (skip_textureless ? "" : " skip=off");
}

bool EstimatorSetting::is_default_robust() const {
  return method == lf::DisparityMethod::Robust && search == lf::DisparitySearch::Auto &&
         skip_textureless;
}

std::vector<EstimatorSetting> estimator_settings(Mode mode) {
  using lf::DisparityMethod;
  std::vector<EstimatorSetting> s;
  for (double a : mode == Mode::Quick ? std::vector<double>{0.0, 0.0625}
                                      : std::vector<double>{0.0, 0.0625, 0.25})
    s.push_back({DisparityMethod::Thesis, a});
  s.push_back({DisparityMethod::Robust, lf::kDefaultAlpha});  // first: its variants compare with it
  s.push_back({DisparityMethod::Robust, lf::kDefaultAlpha, lf::DisparitySearch::Full});
  s.push_back({DisparityMethod::Robust, lf::kDefaultAlpha, lf::DisparitySearch::Auto, false});
  return s;
}

EstimatorSetting estimator_setting(const lf::RenderSettings& s) {
  return {s.method, s.method == lf::DisparityMethod::Robust ? lf::kDefaultAlpha : s.alpha};
}

std::vector<Case> plan(const lf::synth::Scene& scene, Mode mode,
                       const std::vector<lf::Algorithm>& algorithms) {
  const bool quick = mode == Mode::Quick;
  const int mi = std::min(int(scene.grid.pitch_x), int(scene.grid.pitch_y));
  std::vector<int> patches;
  for (double f : {0.19, 0.24, 0.30}) patches.push_back(lf::synth::preset_patch(mi, f));
  patches.erase(std::unique(patches.begin(), patches.end()), patches.end());
  std::vector<Case> cases;
  using lf::Algorithm;
  if (wanted(algorithms, Algorithm::AV)) cases.push_back(make(Algorithm::AV, "-"));
  if (wanted(algorithms, Algorithm::SSP))
    for (int p : patches) {
      Case c = make(Algorithm::SSP, "ps=" + std::to_string(p));
      c.settings.patch = p;
      cases.push_back(c);
    }
  if (wanted(algorithms, Algorithm::SSPB)) {
    const std::vector<double> sigmas = quick ? std::vector<double>{lf::kDefaultSigma}
                                             : std::vector<double>{2.0, lf::kDefaultSigma};
    for (int p : patches) {
      // The default window (eq. 31) and a wide one, both limited to the MI.
      const int widest = lf::floor_to_odd(std::min(2.0 * p - 1, double(mi)));
      std::vector<int> windows = {0, widest};
      for (int w : windows)
        for (double sigma : sigmas) {
          Case c = make(Algorithm::SSPB, "ps=" + std::to_string(p) +
                                             " ws=" + (w ? std::to_string(w) : "def") +
                                             " sigma=" + lf::fmt_num(sigma));
          c.settings.patch = p;
          c.settings.window = w;
          c.settings.sigma_x = c.settings.sigma_y = sigma;
          cases.push_back(c);
        }
    }
  }
  // DM/DB from the estimator's map at each setting, and from the true map.
  auto from_map = [](Case c, MapSource source, const EstimatorSetting& e) {
    c.map = source;
    c.settings.alpha = e.alpha;
    c.settings.method = e.method;
    c.params = (source == MapSource::Truth ? std::string("K=truth") : e.label()) +
               (c.params.empty() ? "" : " " + c.params);
    return c;
  };
  const EstimatorSetting thesis{lf::DisparityMethod::Thesis, lf::kDefaultAlpha},
      robust{lf::DisparityMethod::Robust, lf::kDefaultAlpha};
  // The robust map's sub-pixel K rendered too (docs/subpixel-rendering.md).
  auto subpixel = [](Case c) {
    c.settings.subpixel = true;
    c.params = "subpixel" + (c.params.empty() ? "" : " " + c.params);
    return c;
  };
  if (wanted(algorithms, Algorithm::DM)) {
    for (const EstimatorSetting& e : estimator_settings(mode))
      if (e.method == lf::DisparityMethod::Thesis || e.is_default_robust())
        cases.push_back(from_map(make(Algorithm::DM, ""), MapSource::Estimate, e));
    cases.push_back(from_map(subpixel(make(Algorithm::DM, "")), MapSource::Estimate, robust));
    cases.push_back(from_map(make(Algorithm::DM, ""), MapSource::Truth, {}));
    cases.push_back(from_map(subpixel(make(Algorithm::DM, "")), MapSource::Truth, {}));
  }
  if (wanted(algorithms, Algorithm::DB)) {
    const std::vector<double> wsps =
        quick ? std::vector<double>{1.5, 2.0} : std::vector<double>{1.5, 2.0, 3.0};
    for (double w : wsps) {
      Case c = make(Algorithm::DB, "wsp=" + lf::fmt_num(w));
      c.settings.wsp = w;
      cases.push_back(from_map(c, MapSource::Estimate, thesis));
      cases.push_back(from_map(c, MapSource::Estimate, robust));
      cases.push_back(from_map(subpixel(c), MapSource::Estimate, robust));
      cases.push_back(from_map(c, MapSource::Truth, thesis));
      cases.push_back(from_map(subpixel(c), MapSource::Truth, thesis));
    }
  }
  return cases;
}

}  // namespace lfapp::bench
