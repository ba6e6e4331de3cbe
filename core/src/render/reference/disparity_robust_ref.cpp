// Reference robust estimation: docs/robust-estimator.md sections 1-3 written
// out literally, every sum of every candidate from the samples; sections 4-5
// are shared with the fast path (render/disparity_robust_common.hpp).
#include <cstdlib>
#include <limits>

#include "lfview/render/reference.hpp"
#include "render/disparity_robust_common.hpp"
#include "render/general_grid.hpp"

namespace lf::reference {
namespace {

int64_t raw_sample(const Image& image, int x, int y, int c) {
  const size_t k = (size_t(y) * image.width() + x) * image.channels() + c;
  return image.bits() == 16 ? image.data16()[k] : image.data8()[k];
}

// The sums of section 2 for the B x B block at (x0, y0) of the lenslet image
// (A) against the one at (x1, y1) (C).
struct Sums {
  __int128 cov = 0, va = 0, vc = 0;
};
Sums block_sums(const Image& im, int B, int Cc, int x0, int y0, int x1, int y1) {
  const int64_t N = int64_t(B) * B;
  Sums s;
  for (int ch = 0; ch < Cc; ++ch) {
    int64_t sa = 0, saa = 0, sc = 0, scc = 0, sac = 0;
    for (int u = 0; u < B; ++u)
      for (int v = 0; v < B; ++v) {
        const int64_t a = raw_sample(im, x0 + v, y0 + u, ch),
                      c = raw_sample(im, x1 + v, y1 + u, ch);
        sa += a, saa += a * a, sc += c, scc += c * c, sac += a * c;
      }
    s.cov += __int128(N) * sac - __int128(sa) * sc;
    s.va += __int128(N) * saa - __int128(sa) * sa;
    s.vc += __int128(N) * scc - __int128(sc) * sc;
  }
  return s;
}

}  // namespace

DisparityMap estimate_disparity_robust(const LightField& lf, const DisparityParams& p) {
  if (!lf.grid.rectilinear())  // hexagonal or rotated (docs/hexagonal-and-rotated-grids.md)
    return general::estimate_disparity(lf, p, {}, true);
  const DisparityGeometry geo = disparity_geometry(lf, p);
  const LensletGrid& g = lf.grid;
  const int B = geo.block, D = std::max(geo.max_dh, geo.max_dv), rows = g.rows(), cols = g.cols();
  const int64_t maxv = lf.image.bits() == 16 ? 65535 : 255;
  const double inf = std::numeric_limits<double>::infinity();
  std::vector<double> data(size_t(rows) * cols * (D + 1)), omega(size_t(rows) * cols);
  const int di[4] = {0, 0, -1, 1}, dj[4] = {1, -1, 0, 0};  // right, left, top, bottom
  for (int i = 0; i < rows; ++i)
    for (int j = 0; j < cols; ++j) {
      const int ax = g.mi_left(j) + geo.col, ay = g.mi_top(i) + geo.row;
      const size_t q = size_t(i) * cols + j;
      omega[q] =
          detail::texture_weight(block_sums(lf.image, B, geo.colour_channels, ax, ay, ax, ay).va,
                                 int64_t(B) * B, geo.colour_channels, maxv);
      detail::NeighbourCurves curves;
      for (int n = 0; n < 4 && omega[q] > 0; ++n) {
        const int ni = i + di[n], nj = j + dj[n];
        if (ni < 0 || ni >= rows || nj < 0 || nj >= cols) continue;
        std::vector<double>& curve = curves.curve[curves.count++];
        curve.assign(D + 1, inf);
        const bool horizontal = di[n] == 0;
        const int last = horizontal ? g.mi_width() - B : g.mi_height() - B;
        const int limit = horizontal ? geo.max_dh : geo.max_dv;
        for (int pos = 0; pos <= last; ++pos) {
          const int d = std::abs((horizontal ? geo.col : geo.row) - pos);
          if (d > limit) continue;
          const int cx = g.mi_left(nj) + (horizontal ? pos : geo.col);
          const int cy = g.mi_top(ni) + (horizontal ? geo.row : pos);
          const Sums s = block_sums(lf.image, B, geo.colour_channels, ax, ay, cx, cy);
          curve[d] = std::min(curve[d], detail::zncc_cost(s.cov, s.va, s.vc));
        }
      }
      detail::data_term(omega[q], curves, D, &data[q * (D + 1)]);
    }
  return detail::aggregate_robust(rows, cols, D, data, omega);
}

}  // namespace lf::reference
