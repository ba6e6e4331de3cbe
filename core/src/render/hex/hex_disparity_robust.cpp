// The robust estimator on a hexagonal grid (docs/hexagonal-and-rotated-
// grids.md section 6.1, docs/robust-estimator.md), the reference: the
// definition written out literally on the stack with staggered rows, every
// working sample and every sum from the image; the search range, SGM and the
// outputs are the shared ones (render/disparity_robust_common.hpp). The fast
// path (hex_disparity_robust_fast.cpp) is tested against it bit for bit.
#include <algorithm>
#include <cstdlib>
#include <limits>
#include <vector>

#include "render/disparity_robust_common.hpp"
#include "render/hex/hex_render.hpp"

namespace lf::hex {

namespace reference {

DisparityMap estimate_disparity_robust(const LightField& s, const Stagger& st,
                                       const DisparityParams& p) {
  const DisparityGeometry geo = disparity_geometry(s, p);
  const LensletGrid& g = s.grid;
  const int B = geo.block, Cc = geo.colour_channels, rows = g.rows(), cols = g.cols();
  const int w = g.mi_width(), h = g.mi_height();
  const int limit = p.max_disparity < 0 ? std::numeric_limits<int>::max() : p.max_disparity;
  const bool flip = s.flip;
  const detail::ReferenceSamples smp(s, geo, true);
  const int64_t maxv = smp.maxv();
  const double inf = std::numeric_limits<double>::infinity();
  auto data = [&](int i, int j, int lo, int hi, double* out) {
    // The reference block's texture (native samples), its working samples A
    // and their support weights (robust-estimator.md sections 3, 5).
    auto A = [&](int u, int v, int ch) { return smp.at(i, j, geo.row + u, geo.col + v, ch); };
    std::vector<int64_t> wt;
    const double omega = detail::reference_block_weights(
        B, Cc, maxv,
        [&](int u, int v, int ch) { return smp.raw(i, j, geo.row + u, geo.col + v, ch); }, A, wt);
    Neighbour nb[6];
    const int count = hex_neighbours(g, st, i, j, nb);
    detail::NeighbourCurves curves;
    for (int n = 0; n < count && !(omega == 0 && p.skip_textureless); ++n) {
      std::vector<double>& curve = curves.curve[curves.count++];
      curve.assign(hi - lo + 1, inf);
      for (int d = lo; d <= hi; ++d) {
        const CandidatePosition cp = robust_candidate(nb[n], d, flip);
        if (!robust_candidate_fits(cp, geo, d, w, h, limit)) continue;
        const int r0 = geo.row + cp.dr, c0 = geo.col + cp.dc, ni = nb[n].i, nj = nb[n].j;
        // The candidate's sample: the bilinear working samples, 1/256 steps
        // (a weight of zero never reads outside the block).
        auto C = [&](int r, int c, int ch) {
          int64_t v = int64_t(16 - cp.qx) * (16 - cp.qy) * smp.at(ni, nj, r, c, ch);
          if (cp.qx) v += int64_t(cp.qx) * (16 - cp.qy) * smp.at(ni, nj, r, c + 1, ch);
          if (cp.qy) v += int64_t(16 - cp.qx) * cp.qy * smp.at(ni, nj, r + 1, c, ch);
          if (cp.qx && cp.qy) v += int64_t(cp.qx) * cp.qy * smp.at(ni, nj, r + 1, c + 1, ch);
          return v;
        };
        curve[d - lo] = detail::reference_matching_cost(
            B, Cc, wt, A, [&](int u, int v, int ch) { return C(r0 + u, c0 + v, ch); });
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
  return detail::estimate_robust(rows, cols, robust_max_disparity(geo, st, flip, w, h, limit),
                                 p.search, row_terms);
}

}  // namespace reference
}  // namespace lf::hex
