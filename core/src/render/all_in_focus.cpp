// Fast DM and DB: the functions of src/reference/all_in_focus_ref.cpp without
// cutting out and resizing every patch. Each output pixel reads its four
// bilinear source samples straight from the lenslet image through per-size
// coordinate tables, and DB's separable Gaussian weights are precomputed per
// axis as in SSPB. A 180-degree flip before resizing equals resizing and then
// reading the mirrored output pixel, which is what the flip does here.
#include "lfview/render/all_in_focus.hpp"

#include <tbb/parallel_for.h>

#include <cmath>
#include <limits>
#include <type_traits>
#include <vector>

#include "render/relative_gauss.hpp"
#include "render/sample_access.hpp"

namespace lf {
namespace {

using detail::kUnit;
using detail::with_channels;
using detail::with_samples;

// Where output pixel x of an n -> m resize reads: samples lo and hi, weight t of hi.
struct Lerp {
  int lo = 0, hi = 0;
  float t = 0;
};

// tables[n][x] for every source size n in `sizes`, resized to m.
std::vector<std::vector<Lerp>> lerp_tables(const std::vector<int>& sizes, int m) {
  int largest = 0;
  for (int n : sizes) largest = std::max(largest, n);
  std::vector<std::vector<Lerp>> tables(size_t(largest) + 1);
  for (int n : sizes) {
    if (!tables[n].empty()) continue;
    tables[n].resize(m);
    for (int x = 0; x < m; ++x) {
      const double s = resize_source(x, n, m);
      Lerp& l = tables[n][x];
      l.lo = int(std::floor(s));
      l.hi = std::min(l.lo + 1, n - 1);
      l.t = float(s - l.lo);
    }
  }
  return tables;
}

template <class Body>
void parallel_rows(int rows, Body&& body) {
  tbb::parallel_for(tbb::blocked_range<int>(0, rows, 4), [&](const tbb::blocked_range<int>& r) {
    for (int y = r.begin(); y != r.end(); ++y) body(y);
  });
}

// Bilinear value of the block whose rows start at row0/row1 (samples of the
// lo/hi source rows), channel ch, at columns cx.
template <class T, int C>
inline float bilerp(const T* row0, const T* row1, const Lerp& cx, float ty, int ch) {
  const float a = row0[cx.lo * C + ch], b = row0[cx.hi * C + ch];
  const float c = row1[cx.lo * C + ch], d = row1[cx.hi * C + ch];
  const float top = a + cx.t * (b - a), bottom = c + cx.t * (d - c);
  return top + ty * (bottom - top);
}

// SSPB's per-axis taps for cell size M and window S (spec section 4):
// for output coordinate x, `taps` slots of (cell, window pixel, weight), the
// weights relative to the nearest window centre as SSPB's, so that no sigma
// gives 0/0 and sigma -> 0 tends to that nearest contribution.
struct WindowTaps {
  int taps = 0;
  std::vector<int> cell, pixel;
  std::vector<float> weight;
};

WindowTaps window_taps(int cells, int M, int S, double sigma) {
  const int m = (S - 1) / 2, reach = m / M + 1, n = cells * M;
  WindowTaps t;
  t.taps = 2 * reach + 1;
  t.cell.assign(size_t(n) * t.taps, 0);
  t.pixel.assign(size_t(n) * t.taps, 0);
  t.weight.assign(size_t(n) * t.taps, 0.f);
  std::vector<long> q(t.taps);
  std::vector<double> lw(t.taps);
  for (int x = 0; x < n; ++x) {
    const int home = x / M;
    int used = 0;
    long q_min = std::numeric_limits<long>::max();
    const size_t base = size_t(x) * t.taps;
    for (int k = home - reach; k <= home + reach; ++k) {
      const int u = x - (k * M + (M - 1) / 2 - m);
      if (k < 0 || k >= cells || u < 0 || u >= S) continue;
      q[used] = long(u - m) * (u - m);
      q_min = std::min(q_min, q[used]);
      t.cell[base + used] = k;
      t.pixel[base + used] = u;
      ++used;
    }
    double total = 0;
    for (int s = 0; s < used; ++s)
      total += (lw[s] = std::exp(detail::relative_log_gauss(q[s] - q_min, sigma)));
    for (int s = 0; s < used; ++s) t.weight[base + s] = float(lw[s] / total);
    for (int s = used; s < t.taps; ++s) {  // unused slots: a valid address, weight 0
      t.cell[base + s] = t.cell[base];
      t.pixel[base + s] = t.pixel[base];
    }
  }
  return t;
}

}  // namespace

namespace {

// Top-left sample, in the lenslet image, of each MI's block of sizes[q]
// centred on the PoV (q = i * cols + j).
void block_corners(const LensletGrid& g, const ViewParams& view, const std::vector<int>& sizes,
                   std::vector<int>& top, std::vector<int>& left) {
  top.resize(sizes.size());
  left.resize(sizes.size());
  for (int i = 0; i < g.rows(); ++i)
    for (int j = 0; j < g.cols(); ++j) {
      const size_t q = size_t(i) * g.cols() + j;
      const BlockOrigin o = block_origin(g, view, sizes[q]);
      top[q] = g.mi_top(i) + o.row;
      left[q] = g.mi_left(j) + o.col;
    }
}

}  // namespace

ImageF render_dm(const LightField& lf, const DisparityMap& k, const DmParams& p) {
  const DmLayout L = dm_layout(lf.grid, k, p);
  const LensletGrid& g = lf.grid;
  const int M = L.M, cols = g.cols(), Cn = lf.image.channels();
  const size_t stride = size_t(lf.image.width()) * Cn;
  const auto tables = lerp_tables(L.patch, M);
  std::vector<int> top, left;
  block_corners(g, p.view, L.patch, top, left);
  ImageF out(cols * M, g.rows() * M, Cn);
  with_samples(lf.image, [&](const auto* samples) {
    using T = std::remove_cv_t<std::remove_pointer_t<decltype(samples)>>;
    with_channels(Cn, [&](auto channels) {
      constexpr int C = decltype(channels)::value;
      parallel_rows(out.height, [&](int y) {
        const int i = y / M, u = p.view.flip ? M - 1 - y % M : y % M;
        float* dst = &out.at(0, y, 0);
        for (int j = 0; j < cols; ++j) {
          const size_t q = size_t(i) * cols + j;
          const std::vector<Lerp>& tab = tables[L.patch[q]];
          const Lerp ry = tab[u];
          const T* row0 = samples + size_t(top[q] + ry.lo) * stride + size_t(left[q]) * C;
          const T* row1 = samples + size_t(top[q] + ry.hi) * stride + size_t(left[q]) * C;
          for (int v = 0; v < M; ++v, dst += C) {
            const Lerp& cx = tab[p.view.flip ? M - 1 - v : v];
            for (int ch = 0; ch < C; ++ch)
              dst[ch] = bilerp<T, C>(row0, row1, cx, ry.t, ch) * kUnit<T>;
          }
        }
      });
    });
  });
  return out;
}

ImageF render_db(const LightField& lf, const DisparityMap& k, const DbParams& p) {
  const DbLayout L = db_layout(lf.grid, k, p);
  const LensletGrid& g = lf.grid;
  const int M = L.M, S = L.S, cols = g.cols(), Cn = lf.image.channels();
  const size_t stride = size_t(lf.image.width()) * Cn;
  const auto tables = lerp_tables(L.window, S);
  std::vector<int> top, left;
  block_corners(g, p.view, L.window, top, left);
  const WindowTaps ty = window_taps(g.rows(), M, S, p.sigma_y),
                   tx = window_taps(cols, M, S, p.sigma_x);
  auto mirrored = [&](int u) { return p.view.flip ? S - 1 - u : u; };
  ImageF out(cols * M, g.rows() * M, Cn);
  with_samples(lf.image, [&](const auto* samples) {
    using T = std::remove_cv_t<std::remove_pointer_t<decltype(samples)>>;
    with_channels(Cn, [&](auto channels) {
      constexpr int C = decltype(channels)::value;
      parallel_rows(out.height, [&](int y) {
        float* dst = &out.at(0, y, 0);
        for (int a = 0; a < ty.taps; ++a) {
          const size_t sa = size_t(y) * ty.taps + a;
          const float wy = ty.weight[sa] * kUnit<T>;
          if (wy == 0.f) continue;
          const int i = ty.cell[sa], u = mirrored(ty.pixel[sa]);
          for (int x = 0; x < out.width; ++x) {
            float acc[C] = {};
            for (int b = 0; b < tx.taps; ++b) {
              const size_t sb = size_t(x) * tx.taps + b;
              const float wx = tx.weight[sb];
              if (wx == 0.f) continue;
              const size_t q = size_t(i) * cols + tx.cell[sb];
              const std::vector<Lerp>& tab = tables[L.window[q]];
              const Lerp& ry = tab[u];
              const T* row0 = samples + size_t(top[q] + ry.lo) * stride + size_t(left[q]) * C;
              const T* row1 = samples + size_t(top[q] + ry.hi) * stride + size_t(left[q]) * C;
              const Lerp& cx = tab[mirrored(tx.pixel[sb])];
              for (int ch = 0; ch < C; ++ch) acc[ch] += wx * bilerp<T, C>(row0, row1, cx, ry.t, ch);
            }
            for (int ch = 0; ch < C; ++ch) dst[x * C + ch] += wy * acc[ch];
          }
        }
      });
    });
  });
  return out;
}

}  // namespace lf
