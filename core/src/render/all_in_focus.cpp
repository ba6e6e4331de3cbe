// Fast DM and DB: the functions of src/render/reference/all_in_focus_ref.cpp
// without cutting out every patch. DM works one row of cells at a time: each
// patch row is resized along x once (through per-size index tables, a
// gathering loop), then each output row blends two of them. DB works one row
// of cells at a time: each window row that lands in
// it is resized once into a small contiguous buffer (the two source rows
// blended, then resampled) and added with its separable Gaussian weight in a
// contiguous loop. A 180-degree flip before resizing equals resizing and then
// reading the mirrored output pixel, which is what the flip does here.
// Compiled once per SIMD target and dispatched at run time (render_texture.cpp).
// The order is required: the targets, then foreach_target (which re-includes
// this file once per target), then highway.
// clang-format off
#undef HWY_TARGET_INCLUDE
#define HWY_TARGET_INCLUDE "render/all_in_focus.cpp"
#include "render/simd_targets.hpp"
#include <hwy/foreach_target.h>
#include <hwy/highway.h>
// clang-format on

#include "lfview/render/all_in_focus.hpp"

#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <type_traits>
#include <vector>

#include "render/relative_gauss.hpp"
#include "render/row_store.hpp"
#include "render/sample_access.hpp"

#ifndef LF_ALL_IN_FOCUS_TABLES
#define LF_ALL_IN_FOCUS_TABLES  // target-independent set-up, compiled once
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

// The same resize as sample indices into one interleaved row of C channels,
// output sample s = x * C + c (x mirrored when `flip`): out[s] = row[lo[s]] +
// t[s] * (row[hi[s]] - row[lo[s]]), a loop the compiler vectorises (gathers).
struct LerpIndex {
  std::vector<int> lo, hi;
  std::vector<float> t;
};

std::vector<LerpIndex> lerp_indices(const std::vector<std::vector<Lerp>>& tables, int C,
                                    bool flip) {
  std::vector<LerpIndex> out(tables.size());
  for (size_t n = 0; n < tables.size(); ++n) {
    const std::vector<Lerp>& tab = tables[n];
    const int m = int(tab.size());
    LerpIndex& ix = out[n];
    for (int x = 0; x < m; ++x) {
      const Lerp& l = tab[flip ? m - 1 - x : x];
      for (int c = 0; c < C; ++c) {
        ix.lo.push_back(l.lo * C + c);
        ix.hi.push_back(l.hi * C + c);
        ix.t.push_back(l.t);
      }
    }
  }
  return out;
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

// DB's Gaussian weight of window k's pixel u along one axis, [k * S + u]
// (0 where that pixel lands outside the output): each (window, pixel) pair
// reaches exactly one output coordinate, so the taps' weights regroup by it.
std::vector<float> window_weights(const WindowTaps& t, int cells, int S, int repeat) {
  std::vector<float> w(size_t(cells) * S * repeat, 0.f);
  for (size_t slot = 0; slot < t.weight.size(); ++slot)
    if (t.weight[slot] != 0.f)  // unused slots repeat slot 0's address with weight 0
      for (int c = 0; c < repeat; ++c)
        w[(size_t(t.cell[slot]) * S + t.pixel[slot]) * repeat + c] = t.weight[slot];
  return w;
}

}  // namespace
}  // namespace lf
#endif  // LF_ALL_IN_FOCUS_TABLES

HWY_BEFORE_NAMESPACE();
namespace lf {
namespace HWY_NAMESPACE {
namespace {

using detail::kUnit;
using detail::RowStore;
using detail::with_channels;
using detail::with_samples;

namespace hn = hwy::HWY_NAMESPACE;

// out[t] = b[lo[t]] + w[t] * (b[hi[t]] - b[lo[t]]) for t in [begin, end):
// the resize along x, with the target's gathers (GCC does not vectorise the
// plain loop). Multiply and add stay separate (no FMA), so a sample's value is
// the same in the vector body and the scalar tail, on every target.
inline void gather_lerp(const float* HWY_RESTRICT b, const int* HWY_RESTRICT lo,
                        const int* HWY_RESTRICT hi, const float* HWY_RESTRICT w,
                        float* HWY_RESTRICT out, size_t begin, size_t end) {
  const hn::ScalableTag<float> df;
  const hn::RebindToSigned<decltype(df)> di;
  const size_t N = hn::Lanes(df);
  size_t t = begin;
  for (; t + N <= end; t += N) {
    const auto a = hn::GatherIndex(df, b, hn::LoadU(di, lo + t));
    const auto c = hn::GatherIndex(df, b, hn::LoadU(di, hi + t));
    hn::StoreU(hn::Add(a, hn::Mul(hn::LoadU(df, w + t), hn::Sub(c, a))), df, out + t);
  }
  for (; t < end; ++t) {
    const float a = b[lo[t]];
    out[t] = a + w[t] * (b[hi[t]] - a);
  }
}

// The M output rows of cell row i: each cell's patch resized along x row by
// row once (its samples as floats, then gathered through the lerp indices),
// then every output row blends two of those rows (contiguous). The same
// arithmetic, in the same order, as a bilinear sample per output pixel.
template <class T, int C>
void dm_band(const T* samples, size_t stride, const LensletGrid& g, const DmLayout& L,
             const std::vector<std::vector<Lerp>>& tables, const std::vector<LerpIndex>& index,
             const std::vector<int>& top, const std::vector<int>& left, bool flip, int i,
             float* __restrict band, std::vector<float>& row, std::vector<float>& resized) {
  const int M = L.M, cols = g.cols();
  const size_t cell = size_t(M) * C, width = size_t(cols) * cell;
  for (int j = 0; j < cols; ++j) {
    const size_t q = size_t(i) * cols + j;
    const int n = L.patch[q];
    const LerpIndex& ix = index[n];
    const std::vector<Lerp>& tab = tables[n];
    row.resize(size_t(n) * C);
    resized.resize(size_t(n) * cell);
    for (int r = 0; r < n; ++r) {
      const T* __restrict src = samples + size_t(top[q] + r) * stride + size_t(left[q]) * C;
      float* __restrict f = row.data();
      for (int t = 0; t < n * C; ++t) f[t] = float(src[t]);
      gather_lerp(f, ix.lo.data(), ix.hi.data(), ix.t.data(), resized.data() + size_t(r) * cell, 0,
                  cell);
    }
    for (int u = 0; u < M; ++u) {
      const Lerp& ry = tab[flip ? M - 1 - u : u];
      const float* __restrict a = resized.data() + size_t(ry.lo) * cell;
      const float* __restrict b = resized.data() + size_t(ry.hi) * cell;
      float* __restrict d = band + size_t(u) * width + size_t(j) * cell;
      for (size_t s = 0; s < cell; ++s) d[s] = (a[s] + ry.t * (b[s] - a[s])) * kUnit<T>;
    }
  }
}

void DmKernel(const LightField& lf, const DmLayout& L, const DmParams& p,
              const RenderTarget& target) {
  const LensletGrid& g = lf.grid;
  const int M = L.M, cols = g.cols(), Cn = lf.image.channels();
  const size_t stride = size_t(lf.image.width()) * Cn;
  const auto tables = lerp_tables(L.patch, M);
  const auto index = lerp_indices(tables, Cn, p.view.flip);
  std::vector<int> top, left;
  block_corners(g, p.view, L.patch, top, left);
  const RowStore store(target);
  with_samples(lf.image, [&](const auto* samples) {
    using T = std::remove_cv_t<std::remove_pointer_t<decltype(samples)>>;
    with_channels(Cn, [&](auto channels) {
      constexpr int C = decltype(channels)::value;
      tbb::parallel_for(0, g.rows(), [&](int i) {
        thread_local std::vector<float> scratch, row, resized;
        float* band = store.rows(i * M, M, scratch);
        dm_band<T, C>(samples, stride, g, L, tables, index, top, left, p.view.flip, i, band, row,
                      resized);
        for (int r = 0; r < M; ++r) store.store(i * M + r, band + size_t(r) * cols * M * C);
      });
    });
  });
}

// Adds to `band` (the M output rows of cell row i) every window row that
// lands there: per window, its two source rows are blended (contiguous), the
// blend resampled to the S pixels of the resized window row, and that row
// added with its weights (contiguous).
template <class T, int C>
void db_band(const T* samples, size_t stride, const LensletGrid& g, const DbLayout& L,
             const std::vector<std::vector<Lerp>>& tables, const std::vector<LerpIndex>& index,
             const std::vector<int>& top, const std::vector<int>& left,
             const std::vector<float>& wy, const std::vector<float>& wx, int reach, bool flip,
             int i, float* __restrict band, std::vector<float>& blend,
             std::vector<float>& resized) {
  const int M = L.M, S = L.S, m = (S - 1) / 2, cols = g.cols(), width = cols * M;
  const int shift = (M - 1) / 2 - m;  // output coordinate of window pixel 0, relative to its cell
  std::fill(band, band + size_t(M) * width * C, 0.f);
  blend.resize(size_t(S) * C);
  resized.resize(size_t(S) * C);
  for (int k = std::max(0, i - reach); k <= std::min(g.rows() - 1, i + reach); ++k)
    for (int u = 0; u < S; ++u) {
      const int y = k * M + shift + u - i * M;  // row within the band
      if (y < 0 || y >= M) continue;
      const float wyu = wy[size_t(k) * S + u] * kUnit<T>;
      if (wyu == 0.f) continue;
      const int uu = flip ? S - 1 - u : u;
      float* __restrict out = band + size_t(y) * width * C;
      for (int j = 0; j < cols; ++j) {
        const size_t q = size_t(k) * cols + j;
        const int n = L.window[q];
        const std::vector<Lerp>& tab = tables[n];
        const Lerp ry = tab[uu];
        const T* __restrict r0 = samples + size_t(top[q] + ry.lo) * stride + size_t(left[q]) * C;
        const T* __restrict r1 = samples + size_t(top[q] + ry.hi) * stride + size_t(left[q]) * C;
        float* __restrict b = blend.data();
        for (int t = 0; t < n * C; ++t) b[t] = r0[t] + ry.t * (float(r1[t]) - float(r0[t]));
        const int v0 = std::max(0, -(j * M + shift)), v1 = std::min(S, width - (j * M + shift));
        float* __restrict rs = resized.data();
        if (v1 <= v0) continue;
        const LerpIndex& ix = index[n];  // the mirrored window read through it when flipped
        gather_lerp(b, ix.lo.data(), ix.hi.data(), ix.t.data(), rs, size_t(v0) * C, size_t(v1) * C);
        // From the first visible column v0: j * M + shift may be negative at the left edge.
        const float* __restrict w = wx.data() + (size_t(j) * S + v0) * C;
        const float* __restrict r = rs + size_t(v0) * C;
        float* __restrict o = out + size_t(j * M + shift + v0) * C;
        for (int t = 0; t < (v1 - v0) * C; ++t) o[t] += wyu * w[t] * r[t];
      }
    }
}

void DbKernel(const LightField& lf, const DbLayout& L, const DbParams& p,
              const RenderTarget& target) {
  const LensletGrid& g = lf.grid;
  const int M = L.M, S = L.S, cols = g.cols(), Cn = lf.image.channels();
  const size_t stride = size_t(lf.image.width()) * Cn;
  const auto tables = lerp_tables(L.window, S);
  const auto index = lerp_indices(tables, Cn, p.view.flip);
  std::vector<int> top, left;
  block_corners(g, p.view, L.window, top, left);
  const WindowTaps ty = window_taps(g.rows(), M, S, p.sigma_y);
  const std::vector<float> wy = window_weights(ty, g.rows(), S, 1),
                           wx = window_weights(window_taps(cols, M, S, p.sigma_x), cols, S, Cn);
  const int reach = (ty.taps - 1) / 2;
  const RowStore store(target);
  with_samples(lf.image, [&](const auto* samples) {
    using T = std::remove_cv_t<std::remove_pointer_t<decltype(samples)>>;
    with_channels(Cn, [&](auto channels) {
      constexpr int C = decltype(channels)::value;
      tbb::parallel_for(0, g.rows(), [&](int i) {
        thread_local std::vector<float> scratch, blend, resized;
        float* band = store.rows(i * M, M, scratch);
        db_band<T, C>(samples, stride, g, L, tables, index, top, left, wy, wx, reach, p.view.flip,
                      i, band, blend, resized);
        for (int r = 0; r < M; ++r) store.store(i * M + r, band + size_t(r) * cols * M * C);
      });
    });
  });
}

}  // namespace
}  // namespace HWY_NAMESPACE
}  // namespace lf
HWY_AFTER_NAMESPACE();

#if HWY_ONCE
namespace lf {
namespace {

HWY_EXPORT(DmKernel);
HWY_EXPORT(DbKernel);

using detail::require_target;

}  // namespace

void render_dm(const LightField& lf, const DisparityMap& k, const DmParams& p,
               const RenderTarget& target) {
  const DmLayout L = dm_layout(lf.grid, k, p);
  require_target(target, lf.grid.cols() * L.M, lf.grid.rows() * L.M, lf.image.channels(), "DM");
  HWY_DYNAMIC_DISPATCH(DmKernel)(lf, L, p, target);
}

void render_db(const LightField& lf, const DisparityMap& k, const DbParams& p,
               const RenderTarget& target) {
  const DbLayout L = db_layout(lf.grid, k, p);
  require_target(target, lf.grid.cols() * L.M, lf.grid.rows() * L.M, lf.image.channels(), "DB");
  HWY_DYNAMIC_DISPATCH(DbKernel)(lf, L, p, target);
}

ImageF render_dm(const LightField& lf, const DisparityMap& k, const DmParams& p) {
  const int M = dm_layout(lf.grid, k, p).M;
  ImageF out = ImageF::uninitialized(lf.grid.cols() * M, lf.grid.rows() * M, lf.image.channels());
  render_dm(lf, k, p, target_of(out));
  return out;
}

ImageF render_db(const LightField& lf, const DisparityMap& k, const DbParams& p) {
  const int M = db_layout(lf.grid, k, p).M;
  ImageF out = ImageF::uninitialized(lf.grid.cols() * M, lf.grid.rows() * M, lf.image.channels());
  render_db(lf, k, p, target_of(out));
  return out;
}

}  // namespace lf
#endif  // HWY_ONCE
