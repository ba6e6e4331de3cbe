// Reference hexagonal renderers and estimator: docs/hexagonal-and-rotated-
// grids.md sections 3-6 written out literally, one output pixel (or one
// window pixel) at a time, in double. Every fast path is tested against them.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <vector>

#include "lfview/render/reference.hpp"
#include "render/disparity_cost.hpp"
#include "render/hex/hex_render.hpp"

namespace lf::hex {

std::array<Neighbour, 6> hex_directions(const Stagger& st, int i, int j, int shifted) {
  const int s = shifted;
  return {{{i, j - 1, -1, 0},
           {i, j + 1, 1, 0},
           {i - 1, j - 1 + s, -0.5, -st.rho},
           {i - 1, j + s, 0.5, -st.rho},
           {i + 1, j - 1 + s, -0.5, st.rho},
           {i + 1, j + s, 0.5, st.rho}}};
}

int hex_neighbours(const LensletGrid& g, const Stagger& st, int i, int j, Neighbour out[6]) {
  const HexRaster r(g.rows(), g.cols(), st.rho, st.shift0, 1);
  int n = 0;
  for (const Neighbour& d : hex_directions(st, i, j, r.shifted(i)))
    if (d.i >= 0 && d.i < g.rows() && d.j >= 0 && d.j < g.cols()) out[n++] = d;
  return n;
}

int robust_max_disparity(const DisparityGeometry& geo, const Stagger& st, bool flip, int w, int h,
                         int limit) {
  int D = 0;
  for (const Neighbour& n : hex_directions(st, 0, 0, 0))  // the baselines: the same for every MI
    for (int d = 0; d <= w + h; ++d)
      if (robust_candidate_fits(robust_candidate(n, d, flip), geo, d, w, h, limit))
        D = std::max(D, d);
  return D;
}

namespace reference {
namespace {

// MI (i, j)'s stack pixel at row r, column c, clamped to the block, normalised.
double mi(const LightField& s, int i, int j, int r, int c, int ch) {
  const LensletGrid& g = s.grid;
  r = std::clamp(r, 0, g.mi_height() - 1);
  c = std::clamp(c, 0, g.mi_width() - 1);
  return s.image.get(g.mi_left(j) + c, g.mi_top(i) + r, ch);
}

// Bilinear at fractional (r, c), each coordinate clamped to the block first.
double mi_bilinear(const LightField& s, int i, int j, double r, double c, int ch) {
  const LensletGrid& g = s.grid;
  r = std::clamp(r, 0.0, double(g.mi_height() - 1));
  c = std::clamp(c, 0.0, double(g.mi_width() - 1));
  const int r0 = int(std::floor(r)), c0 = int(std::floor(c));
  const double tr = r - r0, tc = c - c0;
  const int r1 = std::min(r0 + 1, g.mi_height() - 1), c1 = std::min(c0 + 1, g.mi_width() - 1);
  return (1 - tr) * ((1 - tc) * mi(s, i, j, r0, c0, ch) + tc * mi(s, i, j, r0, c1, ch)) +
         tr * ((1 - tc) * mi(s, i, j, r1, c0, ch) + tc * mi(s, i, j, r1, c1, ch));
}

double mirrored(double u, int n, bool flip) {
  return flip ? n - 1 - u : u;
}

// SSPB and DB (section 4): windows of `size` centred on the cells of `cell`,
// the value of window pixel (u, v) of MI (i, j) given by `value`.
template <class Value>
ImageF blend(const LightField& s, const Stagger& st, int cell, int size, double sigma_x,
             double sigma_y, Value value) {
  const LensletGrid& g = s.grid;
  const HexRaster R = raster(s, st, cell);
  const int m = (size - 1) / 2, W = R.width(), H = R.height(), C = s.image.channels();
  auto each = [&](auto&& visit) {
    for (int i = 0; i < g.rows(); ++i)
      for (int j = 0; j < g.cols(); ++j)
        for (int u = 0; u < size; ++u)
          for (int v = 0; v < size; ++v) {
            const int y = R.cell_top(i) + (cell - 1) / 2 - m + u;
            const int x = R.cell_left(i, j) + (cell - 1) / 2 - m + v;
            if (y < 0 || y >= H || x < 0 || x >= W) continue;
            const double e = double(long(u - m) * (u - m)) / (2 * sigma_y * sigma_y) +
                             double(long(v - m) * (v - m)) / (2 * sigma_x * sigma_x);
            visit(i, j, u, v, x, y, e);
          }
  };
  std::vector<double> emin(size_t(W) * H, std::numeric_limits<double>::infinity());
  each([&](int, int, int, int, int x, int y, double e) {
    double& best = emin[size_t(y) * W + x];
    best = std::min(best, e);
  });
  std::vector<double> sum(size_t(W) * H * C, 0.0), wsum(size_t(W) * H, 0.0);
  each([&](int i, int j, int u, int v, int x, int y, double e) {
    const size_t q = size_t(y) * W + x;
    const double w = e == emin[q] ? 1.0 : std::exp(emin[q] - e);
    for (int ch = 0; ch < C; ++ch) sum[q * C + ch] += w * value(i, j, u, v, ch);
    wsum[q] += w;
  });
  ImageF out(W, H, C);
  for (int y = 0; y < H; ++y)
    for (int x = 0; x < W; ++x) {
      const size_t q = size_t(y) * W + x;
      if (wsum[q] > 0) {
        for (int ch = 0; ch < C; ++ch) out.at(x, y, ch) = float(sum[q * C + ch] / wsum[q]);
        continue;
      }
      // No window reaches it: its owner's window where it would lie.
      const auto [i, j] = R.owner(x, y);
      const int u = y - R.cell_top(i) - (cell - 1) / 2 + m;
      const int v = x - R.cell_left(i, j) - (cell - 1) / 2 + m;
      for (int ch = 0; ch < C; ++ch) out.at(x, y, ch) = float(value(i, j, u, v, ch));
    }
  return out;
}

}  // namespace

ImageF render_ssp(const LightField& s, const Stagger& st, const SspParams& p) {
  validate(s.grid, p);
  const int P = p.patch, C = s.image.channels();
  const BlockOrigin o = block_origin(s.grid, p.view, P);
  const HexRaster R = raster(s, st, P);
  ImageF out(R.width(), R.height(), C);
  for (int y = 0; y < R.height(); ++y)
    for (int x = 0; x < R.width(); ++x) {
      const auto [i, j] = R.owner(x, y);
      const int u = y - R.cell_top(i), v = x - R.cell_left(i, j);
      for (int ch = 0; ch < C; ++ch)
        out.at(x, y, ch) = float(mi(s, i, j, o.row + int(mirrored(u, P, p.view.flip)),
                                    o.col + int(mirrored(v, P, p.view.flip)), ch));
    }
  return out;
}

ImageF render_sspb(const LightField& s, const Stagger& st, const SspbParams& params) {
  const SspbParams p = resolve(s.grid, params);
  const int W = p.window;
  const BlockOrigin o = block_origin(s.grid, p.view, W);
  return blend(s, st, p.patch, W, p.sigma_x, p.sigma_y, [&](int i, int j, int u, int v, int ch) {
    return mi(s, i, j, o.row + int(mirrored(u, W, p.view.flip)),
              o.col + int(mirrored(v, W, p.view.flip)), ch);
  });
}

ImageF render_dm(const LightField& s, const Stagger& st, const DisparityMap& k, const DmParams& p) {
  const DmLayout L = dm_layout(s.grid, k, p);
  const int M = L.M, C = s.image.channels();
  const HexRaster R = raster(s, st, M);
  ImageF out(R.width(), R.height(), C);
  for (int y = 0; y < R.height(); ++y)
    for (int x = 0; x < R.width(); ++x) {
      const auto [i, j] = R.owner(x, y);
      const int P = L.patch[size_t(i) * s.grid.cols() + j];
      const BlockOrigin o = block_origin(s.grid, p.view, P);
      const double su = (y - R.cell_top(i) + 0.5) * P / M - 0.5;
      const double sv = (x - R.cell_left(i, j) + 0.5) * P / M - 0.5;
      for (int ch = 0; ch < C; ++ch)
        out.at(x, y, ch) = float(mi_bilinear(s, i, j, o.row + mirrored(su, P, p.view.flip),
                                             o.col + mirrored(sv, P, p.view.flip), ch));
    }
  return out;
}

ImageF render_db(const LightField& s, const Stagger& st, const DisparityMap& k, const DbParams& p) {
  const DbLayout L = db_layout(s.grid, k, p);
  const int S = L.S;
  return blend(s, st, L.M, S, p.sigma_x, p.sigma_y, [&](int i, int j, int u, int v, int ch) {
    const int Wn = L.window[size_t(i) * s.grid.cols() + j];
    const BlockOrigin o = block_origin(s.grid, p.view, Wn);
    const double su = (u + 0.5) * Wn / S - 0.5, sv = (v + 0.5) * Wn / S - 0.5;
    return mi_bilinear(s, i, j, o.row + mirrored(su, Wn, p.view.flip),
                       o.col + mirrored(sv, Wn, p.view.flip), ch);
  });
}

namespace {

int64_t raw(const Image& im, int x, int y, int c) {
  const size_t k = (size_t(y) * im.width() + x) * im.channels() + c;
  return im.bits() == 16 ? im.data16()[k] : im.data8()[k];
}

}  // namespace

DisparityMap estimate_disparity(const LightField& s, const Stagger& st, const DisparityParams& p) {
  const DisparityGeometry geo = disparity_geometry(s, p);
  const LensletGrid& g = s.grid;
  const int B = geo.block, h = g.mi_height(), w = g.mi_width();
  const int64_t maxv = s.image.bits() == 16 ? 65535 : 255;
  const int64_t D =
      int64_t(B) * B * geo.colour_channels * (maxv * kBilinearScale) * (maxv * kBilinearScale);
  const int limit = p.max_disparity < 0 ? std::numeric_limits<int>::max() : p.max_disparity;
  DisparityMap K(g.rows(), g.cols());
  for (int i = 0; i < g.rows(); ++i)
    for (int j = 0; j < g.cols(); ++j) {
      Neighbour nb[6];
      const int count = hex_neighbours(g, st, i, j, nb);
      // The earlier neighbours (raster order): left and the two above.
      int earlier[3], e = 0;
      for (int n = 0; n < count; ++n)
        if (nb[n].i < i || (nb[n].i == i && nb[n].j < j)) earlier[e++] = K.at(nb[n].i, nb[n].j);
      const detail::CostContext ctx =
          detail::make_cost_context_mean(D, p.alpha, geo.maxd, earlier, e);
      int sum = 0;
      for (int n = 0; n < count; ++n) {
        bool have = false;
        detail::Candidate best;
        // Every step t whose block lies inside the neighbour's block, both ways.
        const int reach = std::max(w, h) * 2 + 2;
        for (int t = -reach; t <= reach; ++t) {
          const CandidatePosition cp = candidate_position(nb[n], t);
          const int r0 = geo.row + cp.dr, c0 = geo.col + cp.dc;
          // The block and, where a fraction is read, the next row or column.
          if (r0 < 0 || c0 < 0 || r0 + B + (cp.qy > 0) > h || c0 + B + (cp.qx > 0) > w ||
              std::abs(t) > limit)
            continue;
          const int ni = nb[n].i, nj = nb[n].j;
          auto at = [&](int r, int c, int ch) {
            return r < h && c < w ? raw(s.image, g.mi_left(nj) + c, g.mi_top(ni) + r, ch) : 0;
          };
          int64_t ssd = 0;
          for (int u = 0; u < B; ++u)
            for (int v = 0; v < B; ++v)
              for (int ch = 0; ch < geo.colour_channels; ++ch) {
                const int64_t a =
                    raw(s.image, g.mi_left(j) + geo.col + v, g.mi_top(i) + geo.row + u, ch);
                const int r = r0 + u, c = c0 + v;
                const int64_t b = (16 - cp.qx) * (16 - cp.qy) * at(r, c, ch) +
                                  cp.qx * (16 - cp.qy) * at(r, c + 1, ch) +
                                  (16 - cp.qx) * cp.qy * at(r + 1, c, ch) +
                                  cp.qx * cp.qy * at(r + 1, c + 1, ch);
                const int64_t diff = a * kBilinearScale - b;
                ssd += diff * diff;
              }
          const detail::Candidate c{ssd, std::abs(t)};
          if (!have || detail::better(ctx, c, best)) best = c;
          have = true;
        }
        sum += best.d;  // t = 0 always fits: every neighbour has a candidate
      }
      K.at(i, j) = (2 * sum + count) / (2 * count);  // round half up of the mean
    }
  return K;
}

}  // namespace reference
}  // namespace lf::hex
