#include "bench/traffic.hpp"

#include <algorithm>

namespace lfapp::bench {

Traffic traffic(const lf::LightField& lf, const lf::RenderSettings& s, const lf::synth::GroundTruth& truth,
                const lf::ImageF& out) {
  const lf::LensletGrid& g = lf.grid;
  const size_t mis = size_t(g.rows()) * g.cols(), sample = size_t(lf.image.channels()) * (lf.image.bits() / 8);
  const int w = g.mi_width(), h = g.mi_height();
  const int patch = s.patch > 0 ? s.patch : lf::default_patch(g);
  Traffic t;
  t.write_bytes = out.pixels.size() * sizeof(float);
  auto estimator = [&] {
    const int B = s.block > 0 ? s.block : std::max(1, lf::floor_to_odd(3.0 * std::min(w, h) / 8.0));
    return mis * (size_t(B) * w + size_t(h) * B - size_t(B) * B) * sample;
  };
  switch (s.algorithm) {
    case lf::Algorithm::AV: t.read_bytes = mis * sample; break;
    case lf::Algorithm::SSP: t.read_bytes = mis * size_t(patch) * patch * sample; break;
    case lf::Algorithm::SSPB: {
      const lf::SspbParams p = lf::resolve(g, lf::SspbParams{s.view, patch, s.window, s.sigma_x, s.sigma_y});
      t.read_bytes = mis * size_t(p.window) * p.window * sample;
      break;
    }
    case lf::Algorithm::DM:
    case lf::Algorithm::DB: {
      const int largest = lf::largest_odd_block(g, s.view);
      size_t pixels = 0;
      for (int k : truth.k) {
        int p = std::max(1, k);
        if (s.algorithm == lf::Algorithm::DB) {
          if (p % 2 == 0) ++p;
          p = std::clamp(lf::floor_to_odd(p * s.wsp), p, std::max(p, largest));
        }
        p = std::min(p, std::min(w, h));
        pixels += size_t(p) * p;
      }
      t.read_bytes = estimator() + pixels * sample;
      t.write_bytes += mis * sizeof(int);
      break;
    }
  }
  return t;
}

}  // namespace lfapp::bench
