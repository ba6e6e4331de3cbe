// Reference robust estimation: docs/robust-estimator.md sections 1-5 written
// out literally, the flat field summed pixel by pixel over the coarse MIs, every
// working sample and every sum of every candidate from the image; sections 6-8 are shared
// with the fast path (render/disparity_robust_common.hpp).
#include <cstdlib>
#include <limits>

#include "lfview/render/reference.hpp"
#include "render/disparity_robust_common.hpp"
#include "render/general_grid.hpp"

namespace lf::reference {
namespace {

class Samples {
 public:
  Samples(const LightField& lf, const DisparityGeometry& geo)
      : lf_(lf), g_(lf.grid), maxv_(lf.image.bits() == 16 ? 65535 : 255) {
    // Section 2: the flat field at every pixel of the cross, then its gains.
    const int w = g_.mi_width(), h = g_.mi_height();
    std::vector<int64_t> f(size_t(w) * h, 0);
    for (int i = 0; i < g_.rows(); ++i)
      for (int j = 0; j < g_.cols(); ++j)
        for (int r = 0; r < h; ++r)
          for (int c = 0; c < w; ++c)
            for (int ch = 0; ch < geo.colour_channels; ++ch)
              if (detail::in_cross(geo, r, c)) f[size_t(r) * w + c] += raw(i, j, r, c, ch);
    gain_ = detail::flat_gains(f, w, h, geo);
  }
  int64_t maxv() const { return maxv_; }
  // The native sample and the working sample of pixel (r, c) of MI (i, j).
  int64_t raw(int i, int j, int r, int c, int ch) const {
    const Image& im = lf_.image;
    const size_t k =
        (size_t(g_.mi_top(i) + r) * im.width() + g_.mi_left(j) + c) * im.channels() + ch;
    return im.bits() == 16 ? im.data16()[k] : im.data8()[k];
  }
  int64_t at(int i, int j, int r, int c, int ch) const {
    return detail::working_sample(raw(i, j, r, c, ch), gain_[size_t(r) * g_.mi_width() + c], maxv_);
  }

 private:
  const LightField& lf_;
  const LensletGrid& g_;
  int64_t maxv_;
  std::vector<int64_t> gain_;
};

}  // namespace

DisparityMap estimate_disparity_robust(const LightField& lf, const DisparityParams& p) {
  if (!lf.grid.rectilinear())  // hexagonal or rotated (docs/hexagonal-and-rotated-grids.md)
    return general::estimate_disparity(lf, p, {}, true);
  const DisparityGeometry geo = disparity_geometry(lf, p);
  const LensletGrid& g = lf.grid;
  const int B = geo.block, Cc = geo.colour_channels, rows = g.rows(), cols = g.cols();
  const int64_t N = int64_t(B) * B;
  const auto searches = detail::neighbour_searches(g, geo, lf.flip);
  const Samples s(lf, geo);
  const int64_t maxv = s.maxv();
  const double inf = std::numeric_limits<double>::infinity();
  auto data = [&](int i, int j, int lo, int hi, double* out) {
    // The reference block's texture (section 5, native samples), its working
    // samples A and their weights (section 3).
    __int128 va0 = 0;
    for (int ch = 0; ch < Cc; ++ch) {
      int64_t sum = 0, sq = 0;
      for (int u = 0; u < B; ++u)
        for (int v = 0; v < B; ++v) {
          const int64_t x = s.raw(i, j, geo.row + u, geo.col + v, ch);
          sum += x, sq += x * x;
        }
      va0 += __int128(N) * sq - __int128(sum) * sum;
    }
    auto A = [&](int u, int v, int ch) { return s.at(i, j, geo.row + u, geo.col + v, ch); };
    const double omega = detail::texture_weight(va0, N, Cc, maxv);
    std::vector<int64_t> w(static_cast<size_t>(N));
    for (int u = 0; u < B; ++u)
      for (int v = 0; v < B; ++v) {
        int64_t delta = 0;
        for (int ch = 0; ch < Cc; ++ch) delta += std::abs(A(u, v, ch) - A(B / 2, B / 2, ch));
        w[size_t(u) * B + v] = detail::support_weight(delta, maxv);
      }
    detail::NeighbourCurves curves;
    for (const detail::NeighbourSearch& n : searches) {
      const int ni = i + n.di, nj = j + n.dj;
      if ((omega == 0 && p.skip_textureless) || ni < 0 || ni >= rows || nj < 0 || nj >= cols)
        continue;
      std::vector<double>& curve = curves.curve[curves.count++];
      curve.assign(hi - lo + 1, inf);
      for (int d = lo; d <= std::min(hi, n.limit); ++d) {
        const int pos = n.ref + n.step * d;  // the candidate's first row or column
        const int r0 = n.horizontal ? geo.row : pos, c0 = n.horizontal ? pos : geo.col;
        __int128 cov = 0, va = 0, vc = 0;
        for (int ch = 0; ch < Cc; ++ch) {
          int64_t sw = 0, sa = 0, saa = 0, sc = 0, scc = 0, sac = 0;
          for (int u = 0; u < B; ++u)
            for (int v = 0; v < B; ++v) {
              const int64_t wt = w[size_t(u) * B + v], a = A(u, v, ch),
                            c = s.at(ni, nj, r0 + u, c0 + v, ch);
              sw += wt, sa += wt * a, saa += wt * a * a, sc += wt * c, scc += wt * c * c,
                  sac += wt * a * c;
            }
          cov += __int128(sw) * sac - __int128(sa) * sc;
          va += __int128(sw) * saa - __int128(sa) * sa;
          vc += __int128(sw) * scc - __int128(sc) * sc;
        }
        curve[d - lo] = detail::zncc_cost(double(cov), double(va), double(vc));
      }
    }
    detail::data_term(omega, curves, lo, hi, out);
    return omega;
  };
  auto row_terms = [&](int i, int lo, int hi, const std::function<bool(int)>& want, double* out,
                       double* omega) {
    for (int j = 0; j < cols; ++j)
      if (want(j)) omega[j] = data(i, j, lo, hi, out + size_t(j) * (hi - lo + 1));
  };
  return detail::estimate_robust(rows, cols, detail::robust_max_disparity(searches), p.search,
                                 row_terms);
}

}  // namespace lf::reference
