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

DisparityMap estimate_disparity_robust(const LightField& lf, const DisparityParams& p) {
  if (!lf.grid.rectilinear())  // hexagonal or rotated (docs/hexagonal-and-rotated-grids.md)
    return general::estimate_disparity(lf, p, {}, true);
  const DisparityGeometry geo = disparity_geometry(lf, p);
  const LensletGrid& g = lf.grid;
  const int B = geo.block, Cc = geo.colour_channels, rows = g.rows(), cols = g.cols();
  const auto searches = detail::neighbour_searches(g, geo, lf.flip);
  const detail::ReferenceSamples s(lf, geo, false);
  const int64_t maxv = s.maxv();
  const double inf = std::numeric_limits<double>::infinity();
  auto data = [&](int i, int j, int lo, int hi, double* out) {
    // The reference block's texture (section 5, native samples), its working
    // samples A and their weights (section 3).
    auto A = [&](int u, int v, int ch) { return s.at(i, j, geo.row + u, geo.col + v, ch); };
    std::vector<int64_t> w;
    const double omega = detail::reference_block_weights(
        B, Cc, maxv,
        [&](int u, int v, int ch) { return s.raw(i, j, geo.row + u, geo.col + v, ch); }, A, w);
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
        curve[d - lo] = detail::reference_matching_cost(
            B, Cc, w, A, [&](int u, int v, int ch) { return s.at(ni, nj, r0 + u, c0 + v, ch); });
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
