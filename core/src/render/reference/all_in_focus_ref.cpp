// Reference DM and DB: spec sections 6-7 literally, in double, and the
// sub-pixel path and the region of docs/subpixel-rendering.md. Each patch or
// window is cut out (rotated when flipped), resized on its own (sub-pixel:
// sampled at its own scale), then tiled or blended; a region is cut out of
// the whole rendering.
#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "lfview/render/reference.hpp"
#include "render/general_grid.hpp"
#include "render/relative_gauss.hpp"

namespace lf::reference {
namespace {

// An n x n block of MI (i, j) with top-left (r0, c0), rotated by 180 degrees
// when flipped, as doubles in [0, 1]: index (u * n + v) * C + ch.
std::vector<double> cut_block(const LightField& lf, int i, int j, int r0, int c0, int n,
                              bool flip) {
  const int C = lf.image.channels();
  std::vector<double> block(size_t(n) * n * C);
  for (int u = 0; u < n; ++u)
    for (int v = 0; v < n; ++v)
      for (int ch = 0; ch < C; ++ch)
        block[(size_t(u) * n + v) * C + ch] =
            lf.image.get(lf.grid.mi_left(j) + c0 + flip_offset(v, n, flip),
                         lf.grid.mi_top(i) + r0 + flip_offset(u, n, flip), ch);
  return block;
}

// Bilinear resize of an n x n block to m x m with pixel-centre alignment.
std::vector<double> resize_block(const std::vector<double>& src, int n, int m, int C) {
  std::vector<double> dst(size_t(m) * m * C);
  auto at = [&](int u, int v, int ch) { return src[(size_t(u) * n + v) * C + ch]; };
  for (int y = 0; y < m; ++y)
    for (int x = 0; x < m; ++x) {
      const double sy = resize_source(y, n, m), sx = resize_source(x, n, m);
      const int y0 = int(std::floor(sy)), x0 = int(std::floor(sx));
      const int y1 = std::min(y0 + 1, n - 1), x1 = std::min(x0 + 1, n - 1);
      const double ty = sy - y0, tx = sx - x0;
      for (int ch = 0; ch < C; ++ch)
        dst[(size_t(y) * m + x) * C + ch] =
            (1 - ty) * ((1 - tx) * at(y0, x0, ch) + tx * at(y0, x1, ch)) +
            ty * ((1 - tx) * at(y1, x0, ch) + tx * at(y1, x1, ch));
    }
  return dst;
}

// docs/subpixel-rendering.md section 1: MI (i, j)'s m x m pixels at offsets
// (u - (m-1)/2) * Ps / M from the block centre (negated when flipped), each
// the bilinear value there, the position clamped into the MI.
std::vector<double> subpixel_block(const LightField& lf, int i, int j, const ViewParams& view,
                                   double ps, int M, int m) {
  const LensletGrid& g = lf.grid;
  const int C = lf.image.channels(), w = g.mi_width(), h = g.mi_height();
  const double yc = g.center_row() + view.pov_row, xc = g.center_col() + view.pov_col;
  const double f = view.flip ? -1.0 : 1.0, scale = ps / M;
  auto value = [&](int r, int c, int ch) {
    return lf.image.get(g.mi_left(j) + c, g.mi_top(i) + r, ch);
  };
  std::vector<double> block(size_t(m) * m * C);
  for (int u = 0; u < m; ++u)
    for (int v = 0; v < m; ++v) {
      const double y = std::clamp(yc + f * (u - (m - 1) / 2.0) * scale, 0.0, double(h - 1));
      const double x = std::clamp(xc + f * (v - (m - 1) / 2.0) * scale, 0.0, double(w - 1));
      const int y0 = int(std::floor(y)), x0 = int(std::floor(x));
      const int y1 = std::min(y0 + 1, h - 1), x1 = std::min(x0 + 1, w - 1);
      const double ty = y - y0, tx = x - x0;
      for (int ch = 0; ch < C; ++ch)
        block[(size_t(u) * m + v) * C + ch] =
            (1 - ty) * ((1 - tx) * value(y0, x0, ch) + tx * value(y0, x1, ch)) +
            ty * ((1 - tx) * value(y1, x0, ch) + tx * value(y1, x1, ch));
    }
  return block;
}

// The cells of a region (docs/subpixel-rendering.md section 2) cut out of
// the whole rendering.
ImageF cut_region(const ImageF& whole, const LensletGrid& g, const CellRegion& region, int M) {
  const CellRegion r = resolve(g, region);
  if (r.row == 0 && r.col == 0 && r.rows == g.rows() && r.cols == g.cols()) return whole;
  ImageF out(r.cols * M, r.rows * M, whole.channels);
  for (int y = 0; y < out.height; ++y)
    for (int x = 0; x < out.width; ++x)
      for (int ch = 0; ch < out.channels; ++ch)
        out.at(x, y, ch) = whole.at(r.col * M + x, r.row * M + y, ch);
  return out;
}

}  // namespace

ImageF render_dm(const LightField& lf, const DisparityMap& k, const DmParams& p) {
  if (!lf.grid.rectilinear())  // hexagonal or rotated (docs/hexagonal-and-rotated-grids.md)
    return general::render_dm(lf, k, p, true);
  const DmLayout L = dm_layout(lf.grid, k, p);
  const LensletGrid& g = lf.grid;
  const int M = L.M, C = lf.image.channels();
  resolve(g, p.region);  // a bad region fails first
  const std::vector<double> ps =
      p.subpixel ? subpixel_patches(g, k, p.view) : std::vector<double>{};
  ImageF out(g.cols() * M, g.rows() * M, C);
  for (int i = 0; i < g.rows(); ++i)
    for (int j = 0; j < g.cols(); ++j) {
      const size_t q = size_t(i) * g.cols() + j;
      const int P = L.patch[q];
      const BlockOrigin o = block_origin(g, p.view, P);
      const std::vector<double> patch =
          p.subpixel ? subpixel_block(lf, i, j, p.view, ps[q], M, M)
                     : resize_block(cut_block(lf, i, j, o.row, o.col, P, p.view.flip), P, M, C);
      for (int u = 0; u < M; ++u)
        for (int v = 0; v < M; ++v)
          for (int ch = 0; ch < C; ++ch)
            out.at(j * M + v, i * M + u, ch) = float(patch[(size_t(u) * M + v) * C + ch]);
    }
  return cut_region(out, g, p.region, M);
}

ImageF render_db(const LightField& lf, const DisparityMap& k, const DbParams& p) {
  if (!lf.grid.rectilinear())  // hexagonal or rotated (docs/hexagonal-and-rotated-grids.md)
    return general::render_db(lf, k, p, true);
  const DbLayout L = db_layout(lf.grid, k, p);
  const LensletGrid& g = lf.grid;
  const int M = L.M, S = L.S, m = (S - 1) / 2, C = lf.image.channels();
  resolve(g, p.region);  // a bad region fails first
  const std::vector<double> ps =
      p.subpixel ? subpixel_patches(g, k, p.view) : std::vector<double>{};
  const int out_w = g.cols() * M, out_h = g.rows() * M;
  // Where window pixel (u, v) of MI (i, j) lands, as SSPB with patch M, window S.
  auto for_each_contribution = [&](auto&& visit) {
    for (int i = 0; i < g.rows(); ++i)
      for (int j = 0; j < g.cols(); ++j)
        for (int u = 0; u < S; ++u)
          for (int v = 0; v < S; ++v) {
            const int y = i * M + (M - 1) / 2 - m + u, x = j * M + (M - 1) / 2 - m + v;
            if (y < 0 || y >= out_h || x < 0 || x >= out_w) continue;
            visit(i, j, u, v, x, y, long(u - m) * (u - m), long(v - m) * (v - m));
          }
  };
  // Pass 1: the nearest window centre reaching every output pixel, per axis,
  // to take the weights relative to (spec section 4, numerical limits; the
  // contributions are rows x columns of windows as in SSPB).
  const long kFar = std::numeric_limits<long>::max();
  std::vector<long> min_qy(size_t(out_w) * out_h, kFar), min_qx(size_t(out_w) * out_h, kFar);
  for_each_contribution([&](int, int, int, int, int x, int y, long qy, long qx) {
    const size_t q = size_t(y) * out_w + x;
    min_qy[q] = std::min(min_qy[q], qy);
    min_qx[q] = std::min(min_qx[q], qx);
  });
  // Pass 2: each MI's window resized to S x S, blended as eq. 11.
  std::vector<double> sum(size_t(out_w) * out_h * C, 0.0), wsum(size_t(out_w) * out_h, 0.0);
  int ci = -1, cj = -1;
  std::vector<double> window;
  for_each_contribution([&](int i, int j, int u, int v, int x, int y, long qy, long qx) {
    if (i != ci || j != cj) {
      const size_t cell = size_t(i) * g.cols() + j;
      const int W = L.window[cell];
      const BlockOrigin o = block_origin(g, p.view, W);
      window = p.subpixel
                   ? subpixel_block(lf, i, j, p.view, ps[cell], M, S)
                   : resize_block(cut_block(lf, i, j, o.row, o.col, W, p.view.flip), W, S, C);
      ci = i;
      cj = j;
    }
    const size_t q = size_t(y) * out_w + x;
    const double w = std::exp(detail::relative_log_gauss(qy - min_qy[q], p.sigma_y) +
                              detail::relative_log_gauss(qx - min_qx[q], p.sigma_x));
    for (int ch = 0; ch < C; ++ch) sum[q * C + ch] += w * window[(size_t(u) * S + v) * C + ch];
    wsum[q] += w;
  });
  ImageF out(out_w, out_h, C);
  for (size_t q = 0; q < wsum.size(); ++q)
    for (int ch = 0; ch < C; ++ch) out.pixels[q * C + ch] = float(sum[q * C + ch] / wsum[q]);
  return cut_region(out, g, p.region, M);
}

}  // namespace lf::reference
