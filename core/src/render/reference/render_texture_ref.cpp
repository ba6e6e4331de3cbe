// Reference AV, SSP and SSPB: the spec's formulas, literally, in double.
#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "lfview/render/reference.hpp"
#include "render/general_grid.hpp"
#include "render/relative_gauss.hpp"

namespace lf::reference {
namespace {

// Value of MI (i, j) pixel (r, c), channel ch, normalised (spec section 1).
double mi_pixel(const LightField& lf, int i, int j, int r, int c, int ch) {
  return lf.image.get(lf.grid.mi_left(j) + c, lf.grid.mi_top(i) + r, ch);
}

}  // namespace

ImageF render_av(const LightField& lf, const AvParams& p) {
  if (!lf.grid.rectilinear())  // hexagonal or rotated (docs/hexagonal-and-rotated-grids.md)
    return general::render_av(lf, p, true);
  validate(lf.grid, p);
  const LensletGrid& g = lf.grid;
  ImageF out(g.cols(), g.rows(), lf.image.channels());
  for (int i = 0; i < g.rows(); ++i)
    for (int j = 0; j < g.cols(); ++j)
      for (int ch = 0; ch < out.channels; ++ch)
        out.at(j, i, ch) = float(mi_pixel(lf, i, j, g.center_row() + p.view.pov_row,
                                          g.center_col() + p.view.pov_col, ch));
  return out;
}

ImageF render_ssp(const LightField& lf, const SspParams& p) {
  if (!lf.grid.rectilinear())  // hexagonal or rotated (docs/hexagonal-and-rotated-grids.md)
    return general::render_ssp(lf, p, true);
  validate(lf.grid, p);
  const LensletGrid& g = lf.grid;
  const int P = p.patch;
  const BlockOrigin o = block_origin(g, p.view, P);
  ImageF out(g.cols() * P, g.rows() * P, lf.image.channels());
  for (int i = 0; i < g.rows(); ++i)
    for (int j = 0; j < g.cols(); ++j)
      for (int u = 0; u < P; ++u)
        for (int v = 0; v < P; ++v)
          for (int ch = 0; ch < out.channels; ++ch)
            out.at(j * P + v, i * P + u, ch) =
                float(mi_pixel(lf, i, j, o.row + flip_offset(u, P, p.view.flip),
                               o.col + flip_offset(v, P, p.view.flip), ch));
  return out;
}

ImageF render_sspb(const LightField& lf, const SspbParams& params) {
  if (!lf.grid.rectilinear())  // hexagonal or rotated (docs/hexagonal-and-rotated-grids.md)
    return general::render_sspb(lf, params, true);
  const SspbParams p = resolve(lf.grid, params);
  const LensletGrid& g = lf.grid;
  const int P = p.patch, W = p.window, m = (W - 1) / 2;
  const int out_w = g.cols() * P, out_h = g.rows() * P, C = lf.image.channels();
  const BlockOrigin o = block_origin(g, p.view, W);

  // Pass 1: the nearest window centre reaching every output pixel, per axis
  // (the set of contributions is rows x columns of windows, so the largest
  // weight has the smallest squared offset in each axis). Weights are then
  // taken relative to it (spec section 4, numerical limits).
  const long kFar = std::numeric_limits<long>::max();
  PixelVector<long> min_qy(size_t(out_w) * out_h, kFar), min_qx(size_t(out_w) * out_h, kFar);
  auto for_each_contribution = [&](auto&& visit) {
    for (int i = 0; i < g.rows(); ++i)
      for (int j = 0; j < g.cols(); ++j)
        for (int u = 0; u < W; ++u)
          for (int v = 0; v < W; ++v) {
            const int y = i * P + (P - 1) / 2 - m + u, x = j * P + (P - 1) / 2 - m + v;
            if (y < 0 || y >= out_h || x < 0 || x >= out_w) continue;  // dropped (fig. 28)
            visit(i, j, u, v, x, y, long(u - m) * (u - m), long(v - m) * (v - m));
          }
  };
  for_each_contribution([&](int, int, int, int, int x, int y, long qy, long qx) {
    const size_t k = size_t(y) * out_w + x;
    min_qy[k] = std::min(min_qy[k], qy);
    min_qx[k] = std::min(min_qx[k], qx);
  });

  // Pass 2: the weighted mean of eq. 11.
  PixelVector<double> sum(size_t(out_w) * out_h * C, 0.0), wsum(size_t(out_w) * out_h, 0.0);
  for_each_contribution([&](int i, int j, int u, int v, int x, int y, long qy, long qx) {
    const size_t k = size_t(y) * out_w + x;
    const double w = std::exp(detail::relative_log_gauss(qy - min_qy[k], p.sigma_y) +
                              detail::relative_log_gauss(qx - min_qx[k], p.sigma_x));
    const int r = o.row + flip_offset(u, W, p.view.flip),
              c = o.col + flip_offset(v, W, p.view.flip);
    for (int ch = 0; ch < C; ++ch) sum[k * C + ch] += w * mi_pixel(lf, i, j, r, c, ch);
    wsum[k] += w;
  });
  ImageF out(out_w, out_h, C);
  for (size_t k = 0; k < wsum.size(); ++k)
    for (int ch = 0; ch < C; ++ch) out.pixels[k * C + ch] = float(sum[k * C + ch] / wsum[k]);
  return out;
}

}  // namespace lf::reference
