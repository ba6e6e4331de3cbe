#include "bench/traffic.hpp"

#include <algorithm>
#include <numeric>

namespace lfapp::bench {

Traffic traffic(const lf::LightField& lf, const lf::RenderSettings& s, const lf::DisparityMap* map,
                const lf::ImageF& out) {
  return traffic(lf, s, map, out.pixels.size() * sizeof(float));
}

Traffic traffic(const lf::LightField& lf, const lf::RenderSettings& s, const lf::DisparityMap* map,
                size_t write_bytes) {
  const lf::LensletGrid& g = lf.grid;
  const size_t mis = size_t(g.rows()) * g.cols(),
               sample = size_t(lf.image.channels()) * (lf.image.bits() / 8);
  const int patch = s.patch > 0 ? s.patch : lf::default_patch(g);
  auto squares = [](const std::vector<int>& sizes) {
    return std::accumulate(sizes.begin(), sizes.end(), size_t(0),
                           [](size_t a, int n) { return a + size_t(n) * n; });
  };
  Traffic t;
  t.write_bytes = write_bytes;
  switch (s.algorithm) {
    case lf::Algorithm::AV:
      t.read_bytes = mis * sample;
      break;
    case lf::Algorithm::SSP:
      t.read_bytes = mis * size_t(patch) * patch * sample;
      break;
    case lf::Algorithm::SSPB: {
      const lf::SspbParams p =
          lf::resolve(g, lf::SspbParams{s.view, patch, s.window, s.sigma_x, s.sigma_y});
      t.read_bytes = mis * size_t(p.window) * p.window * sample;
      break;
    }
    case lf::Algorithm::DM:
      t.read_bytes = squares(lf::dm_layout(g, *map, lf::DmParams{s.view}).patch) * sample;
      break;
    case lf::Algorithm::DB:
      t.read_bytes =
          squares(
              lf::db_layout(g, *map, lf::DbParams{s.view, s.wsp, s.sigma_x, s.sigma_y}).window) *
          sample;
      break;
  }
  return t;
}

Traffic estimator_traffic(const lf::LightField& lf, const lf::DisparityParams& params) {
  const lf::LensletGrid& g = lf.grid;
  const size_t mis = size_t(g.rows()) * g.cols(),
               sample = size_t(lf.image.channels()) * (lf.image.bits() / 8);
  const size_t w = g.mi_width(), h = g.mi_height(), B = lf::resolve(g, params).block;
  return {mis * (B * w + h * B - B * B) * sample, mis * sizeof(int)};
}

}  // namespace lfapp::bench
