// Reference disparity estimation: spec section 5 written out literally, one
// micro image at a time in raster order, every candidate in full.
#include <cstdlib>

#include "lfview/render/reference.hpp"
#include "render/disparity_cost.hpp"
#include "render/general_grid.hpp"

namespace lf::reference {
namespace {

// Native sample value of lenslet-image pixel (x, y), channel c.
int64_t raw_sample(const Image& image, int x, int y, int c) {
  const size_t k = (size_t(y) * image.width() + x) * image.channels() + c;
  return image.bits() == 16 ? image.data16()[k] : image.data8()[k];
}

// Exact SSD between the reference block of MI (i, j) and the B x B block with
// top-left (r0, c0) in MI (ni, nj), over the colour channels.
int64_t block_ssd(const LightField& lf, const DisparityGeometry& geo, int i, int j, int ni, int nj,
                  int r0, int c0) {
  const LensletGrid& g = lf.grid;
  int64_t sum = 0;
  for (int u = 0; u < geo.block; ++u)
    for (int v = 0; v < geo.block; ++v)
      for (int ch = 0; ch < geo.colour_channels; ++ch) {
        const int64_t a =
            raw_sample(lf.image, g.mi_left(j) + geo.col + v, g.mi_top(i) + geo.row + u, ch);
        const int64_t b = raw_sample(lf.image, g.mi_left(nj) + c0 + v, g.mi_top(ni) + r0 + u, ch);
        sum += (a - b) * (a - b);
      }
  return sum;
}

}  // namespace

DisparityMap estimate_disparity(const LightField& lf, const DisparityParams& params) {
  if (!lf.grid.rectilinear())  // hexagonal or rotated (docs/hexagonal-and-rotated-grids.md)
    return general::estimate_disparity(lf, params, {}, true);
  const DisparityParams p = resolve(lf.grid, params);
  if (p.method == DisparityMethod::Robust) return reference::estimate_disparity_robust(lf, p);
  const DisparityGeometry geo = disparity_geometry(lf, p);
  const LensletGrid& g = lf.grid;
  const int B = geo.block;
  const int64_t maxv = lf.image.bits() == 16 ? 65535 : 255;
  const int64_t D = int64_t(B) * B * geo.colour_channels * maxv * maxv;
  DisparityMap K(g.rows(), g.cols());
  struct Neighbour {
    int di, dj;
  };
  const Neighbour neighbours[4] = {{0, 1}, {0, -1}, {-1, 0}, {1, 0}};  // right, left, top, bottom
  for (int i = 0; i < g.rows(); ++i)
    for (int j = 0; j < g.cols(); ++j) {
      const detail::CostContext ctx = detail::make_cost_context(
          D, p.alpha, geo.maxd, j > 0 ? K.at(i, j - 1) : -1, i > 0 ? K.at(i - 1, j) : -1);
      int sum = 0, count = 0;
      for (const Neighbour& n : neighbours) {
        const int ni = i + n.di, nj = j + n.dj;
        if (ni < 0 || ni >= g.rows() || nj < 0 || nj >= g.cols()) continue;
        const bool horizontal = n.di == 0;
        const int last = horizontal ? g.mi_width() - B : g.mi_height() - B;
        const int limit = horizontal ? geo.max_dh : geo.max_dv;
        bool have = false;
        detail::Candidate best;
        for (int pos = 0; pos <= last; ++pos) {
          const int d = std::abs((horizontal ? geo.col : geo.row) - pos);
          if (d > limit) continue;
          const detail::Candidate c{horizontal ? block_ssd(lf, geo, i, j, ni, nj, geo.row, pos)
                                               : block_ssd(lf, geo, i, j, ni, nj, pos, geo.col),
                                    d};
          if (!have || detail::better(ctx, c, best)) best = c;
          have = true;
        }
        sum += best.d;
        ++count;
      }
      K.at(i, j) = (2 * sum + count) / (2 * count);  // round half up of the mean (eq. 15)
    }
  return K;
}

}  // namespace lf::reference
