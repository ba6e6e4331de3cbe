// Fast DM and DB, integer and sub-pixel (docs/subpixel-rendering.md), whole
// or a region of cells: the functions of src/render/reference/all_in_focus_ref.cpp
// without cutting out every patch. Both paths read through per-MI source
// tables (Sources), so they are one kernel. DM works one row of cells at a
// time: each patch row is resized along x once (through index tables, a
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

#include "render/general_grid.hpp"
#include "render/relative_gauss.hpp"
#include "render/row_lerp-inl.hpp"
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

// Where each MI's output cell (DM) or window (DB) of m x m pixels reads, on
// the integer path and the sub-pixel one alike: per MI q, the top-left
// sample (in the lenslet image) of the source span it reads, the span's
// width, and m lerps per axis relative to that corner (ty for rows, tx for
// columns; the flip reads them mirrored).
struct Sources {
  std::vector<int> top, left, width;
  int max_width = 0;
  std::vector<const Lerp*> ty, tx;
  std::vector<std::vector<Lerp>> tables;  // what ty and tx point into
  std::vector<int> tx_table;              // tx[q] == tables[tx_table[q]].data()
};

// The lerp_indices of every table some MI's tx reads (the others left empty).
std::vector<LerpIndex> column_indices(const Sources& s, int C, bool flip) {
  std::vector<std::vector<Lerp>> used(s.tables.size());
  for (int t : s.tx_table)
    if (used[t].empty()) used[t] = s.tables[t];
  return lerp_indices(used, C, flip);
}

// Spec sections 6-7: MI q's block of sizes[q] centred on the PoV, resized to m.
Sources integer_sources(const LensletGrid& g, const ViewParams& view, const std::vector<int>& sizes,
                        int m) {
  Sources s;
  s.tables = lerp_tables(sizes, m);
  const size_t n = sizes.size();
  s.top.resize(n), s.left.resize(n), s.width.resize(n), s.ty.resize(n), s.tx.resize(n);
  s.tx_table.assign(sizes.begin(), sizes.end());
  for (int i = 0; i < g.rows(); ++i)
    for (int j = 0; j < g.cols(); ++j) {
      const size_t q = size_t(i) * g.cols() + j;
      const BlockOrigin o = block_origin(g, view, sizes[q]);
      s.top[q] = g.mi_top(i) + o.row;
      s.left[q] = g.mi_left(j) + o.col;
      s.width[q] = sizes[q];
      s.max_width = std::max(s.max_width, sizes[q]);
      s.ty[q] = s.tx[q] = s.tables[sizes[q]].data();
    }
  return s;
}

// docs/subpixel-rendering.md section 1: pixel u of m shows the MI at offset
// (u - (m-1)/2) * Ps / M from the block centre, clamped into the MI.
Sources subpixel_sources(const LensletGrid& g, const ViewParams& view,
                         const std::vector<double>& ps, int M, int m) {
  Sources s;
  const size_t n = ps.size();
  s.top.resize(n), s.left.resize(n), s.width.resize(n), s.ty.resize(n), s.tx.resize(n);
  s.tables.resize(2 * n);
  s.tx_table.resize(n);
  const double yc = g.center_row() + view.pov_row, xc = g.center_col() + view.pov_col;
  auto axis = [&](double centre, double scale, int extent, std::vector<Lerp>& tab) {
    tab.resize(m);
    for (int u = 0; u < m; ++u) {
      const double x = std::clamp(centre + (u - (m - 1) / 2.0) * scale, 0.0, double(extent - 1));
      Lerp& l = tab[u];
      l.lo = int(std::floor(x));
      l.hi = std::min(l.lo + 1, extent - 1);
      l.t = float(x - l.lo);
    }
    const int first = tab[0].lo;  // the positions grow with u
    for (Lerp& l : tab) l.lo -= first, l.hi -= first;
    return std::pair{first, tab[m - 1].hi + 1};  // the span's start and width
  };
  for (int i = 0; i < g.rows(); ++i)
    for (int j = 0; j < g.cols(); ++j) {
      const size_t q = size_t(i) * g.cols() + j;
      const double scale = ps[q] / M;
      const auto [r0, rows] = axis(yc, scale, g.mi_height(), s.tables[2 * q]);
      const auto [c0, cols] = axis(xc, scale, g.mi_width(), s.tables[2 * q + 1]);
      (void)rows;
      s.top[q] = g.mi_top(i) + r0;
      s.left[q] = g.mi_left(j) + c0;
      s.width[q] = cols;
      s.max_width = std::max(s.max_width, cols);
      s.ty[q] = s.tables[2 * q].data();
      s.tx[q] = s.tables[2 * q + 1].data();
      s.tx_table[q] = int(2 * q + 1);
    }
  return s;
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
using detail::prefetch_block;
using detail::RowStore;
using detail::with_channels;
using detail::with_samples;
using lf::HWY_NAMESPACE::kRowRoom;

namespace hn = hwy::HWY_NAMESPACE;

// The M output rows of cell row i (the region's columns): each cell's source
// rows resized along x once (its samples as floats, then gathered through the
// lerp indices), then every output row blends two of those rows
// (contiguous). The same arithmetic, in the same order, as a bilinear sample
// per output pixel: top = a + tx (b - a), bottom likewise, top + ty (bottom - top).
template <class T, int C>
void dm_band(const T* samples, const T* end, size_t stride, const LensletGrid& g, int M,
             const Sources& src, const std::vector<LerpIndex>& index, bool flip,
             const CellRegion& region, int i, float* __restrict band, std::vector<float>& row,
             std::vector<float>& resized) {
  const int cols = g.cols();
  const size_t cell = size_t(M) * C, width = size_t(region.cols) * cell;
  for (int j = region.col; j < region.col + region.cols; ++j) {
    const size_t q = size_t(i) * cols + j;
    const int n = src.width[q];
    const int rows = src.ty[q][M - 1].hi + 1;  // the positions grow with u
    const LerpIndex& ix = index[src.tx_table[q]];
    row.resize(size_t(n) * C + kRowRoom);
    resized.resize(size_t(rows) * cell);
    if (j + 1 < region.col + region.cols)  // the next MI's rows, while this one is resized
      prefetch_block(samples + size_t(src.top[q + 1]) * stride + size_t(src.left[q + 1]) * C,
                     stride, src.ty[q + 1][M - 1].hi + 1, src.width[q + 1] * C);
    for (int r = 0; r < rows; ++r) {
      const T* s = samples + size_t(src.top[q] + r) * stride + size_t(src.left[q]) * C;
      float* f = row.data();
      blend_rows(s, s, 0.f, 1.f, f, 0, n * C, end);  // the row as floats
      gather_lerp(f, row.size(), ix.lo.data(), ix.hi.data(), ix.t.data(),
                  resized.data() + size_t(r) * cell, 0, cell);
    }
    for (int u = 0; u < M; ++u) {
      const Lerp& ry = src.ty[q][flip ? M - 1 - u : u];
      const float* __restrict a = resized.data() + size_t(ry.lo) * cell;
      const float* __restrict b = resized.data() + size_t(ry.hi) * cell;
      float* __restrict d = band + size_t(u) * width + size_t(j - region.col) * cell;
      for (size_t t = 0; t < cell; ++t) d[t] = (a[t] + ry.t * (b[t] - a[t])) * kUnit<T>;
    }
  }
}

void DmKernel(const LightField& lf, int M, const Sources& src, const ViewParams& view,
              const CellRegion& region, const RenderTarget& target) {
  const int Cn = lf.image.channels();
  const size_t stride = size_t(lf.image.width()) * Cn;
  const std::vector<LerpIndex> index = column_indices(src, Cn, view.flip);
  const RowStore store(target);
  with_samples(lf.image, [&](const auto* samples) {
    using T = std::remove_cv_t<std::remove_pointer_t<decltype(samples)>>;
    const T* end = samples + size_t(lf.image.height()) * stride;  // blend_rows reads up to here
    with_channels(Cn, [&](auto channels) {
      constexpr int C = decltype(channels)::value;
      tbb::parallel_for(region.row, region.row + region.rows, [&](int i) {
        thread_local std::vector<float> scratch, row, resized;
        const int y0 = (i - region.row) * M;
        float* band = store.rows(y0, M, scratch);
        dm_band<T, C>(samples, end, stride, lf.grid, M, src, index, view.flip, region, i, band, row,
                      resized);
        const size_t width = size_t(region.cols) * M * C;
        for (int r = 0; r < M; ++r) store.store(y0 + r, band + size_t(r) * width);
      });
    });
  });
}

// Adds to `band` (the M output rows of cell row i, the region's columns)
// every window row that lands there: per window, its two source rows are
// blended (contiguous), the blend resampled to the S pixels of the resized
// window row, and that row added with its weights (contiguous). Every output
// pixel receives its contributions in the order of (window row, window
// column) whatever the region, so a region's pixels equal the whole image's.
template <class T, int C>
void db_band(const T* samples, const T* end, size_t stride, const LensletGrid& g, int M, int S,
             const Sources& src, const std::vector<float>& wy, const std::vector<float>& wx,
             const std::vector<LerpIndex>& index, int reach, bool flip, const CellRegion& region,
             int i, float* __restrict band, std::vector<float>& blend,
             std::vector<float>& resized) {
  const int m = (S - 1) / 2, cols = g.cols();
  const int x_begin = region.col * M, width = region.cols * M;
  const int shift = (M - 1) / 2 - m;  // output coordinate of window pixel 0, relative to its cell
  std::fill(band, band + size_t(M) * width * C, 0.f);
  blend.resize(size_t(src.max_width) * C + kRowRoom);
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
        const int x0 = j * M + shift - x_begin;  // window pixel 0 in the band's columns
        const int v0 = std::max(0, -x0), v1 = std::min(S, width - x0);
        if (v0 >= v1) continue;  // this window misses the region
        const size_t q = size_t(k) * cols + j;
        const int n = src.width[q];
        const Lerp ry = src.ty[q][uu];
        const T* __restrict r0 =
            samples + size_t(src.top[q] + ry.lo) * stride + size_t(src.left[q]) * C;
        const T* __restrict r1 =
            samples + size_t(src.top[q] + ry.hi) * stride + size_t(src.left[q]) * C;
        float* b = blend.data();
        blend_rows(r0, r1, ry.t, 1.f, b, 0, n * C, end);
        float* __restrict rs = resized.data();
        const LerpIndex& ix = index[src.tx_table[q]];  // mirrored when flipped
        gather_lerp(b, blend.size(), ix.lo.data(), ix.hi.data(), ix.t.data(), rs, size_t(v0) * C,
                    size_t(v1) * C);
        // From the first visible column v0: x0 may be negative at the band's left edge.
        const float* __restrict w = wx.data() + (size_t(j) * S + v0) * C;
        const float* __restrict r = rs + size_t(v0) * C;
        float* __restrict o = out + size_t(x0 + v0) * C;
        for (int t = 0; t < (v1 - v0) * C; ++t) o[t] += wyu * w[t] * r[t];
      }
    }
}

void DbKernel(const LightField& lf, int M, int S, const Sources& src, const DbParams& p,
              const CellRegion& region, const RenderTarget& target) {
  const LensletGrid& g = lf.grid;
  const int cols = g.cols(), Cn = lf.image.channels();
  const size_t stride = size_t(lf.image.width()) * Cn;
  const WindowTaps ty = window_taps(g.rows(), M, S, p.sigma_y);
  const std::vector<float> wy = window_weights(ty, g.rows(), S, 1),
                           wx = window_weights(window_taps(cols, M, S, p.sigma_x), cols, S, Cn);
  const int reach = (ty.taps - 1) / 2;
  const std::vector<LerpIndex> index = column_indices(src, Cn, p.view.flip);
  const RowStore store(target);
  with_samples(lf.image, [&](const auto* samples) {
    using T = std::remove_cv_t<std::remove_pointer_t<decltype(samples)>>;
    const T* end = samples + size_t(lf.image.height()) * stride;  // blend_rows reads up to here
    with_channels(Cn, [&](auto channels) {
      constexpr int C = decltype(channels)::value;
      tbb::parallel_for(region.row, region.row + region.rows, [&](int i) {
        thread_local std::vector<float> scratch, blend, resized;
        const size_t row = size_t(region.cols) * M * C;
        const int y0 = (i - region.row) * M;
        float* band = store.rows(y0, M, scratch);
        db_band<T, C>(samples, end, stride, g, M, S, src, wy, wx, index, reach, p.view.flip, region,
                      i, band, blend, resized);
        for (int r = 0; r < M; ++r) store.store(y0 + r, band + r * row);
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
  if (!lf.grid.rectilinear())  // hexagonal or rotated (docs/hexagonal-and-rotated-grids.md)
    return general::render_dm(lf, k, p, target);
  const DmLayout L = dm_layout(lf.grid, k, p);
  const CellRegion region = resolve(lf.grid, p.region);
  const Sources src =
      p.subpixel ? subpixel_sources(lf.grid, p.view, subpixel_patches(lf.grid, k, p.view), L.M, L.M)
                 : integer_sources(lf.grid, p.view, L.patch, L.M);
  require_target(target, region.cols * L.M, region.rows * L.M, lf.image.channels(), "DM");
  HWY_DYNAMIC_DISPATCH(DmKernel)(lf, L.M, src, p.view, region, target);
}

void render_db(const LightField& lf, const DisparityMap& k, const DbParams& p,
               const RenderTarget& target) {
  if (!lf.grid.rectilinear())  // hexagonal or rotated (docs/hexagonal-and-rotated-grids.md)
    return general::render_db(lf, k, p, target);
  const DbLayout L = db_layout(lf.grid, k, p);
  const CellRegion region = resolve(lf.grid, p.region);
  const Sources src =
      p.subpixel ? subpixel_sources(lf.grid, p.view, subpixel_patches(lf.grid, k, p.view), L.M, L.S)
                 : integer_sources(lf.grid, p.view, L.window, L.S);
  require_target(target, region.cols * L.M, region.rows * L.M, lf.image.channels(), "DB");
  HWY_DYNAMIC_DISPATCH(DbKernel)(lf, L.M, L.S, src, p, region, target);
}

ImageF render_dm(const LightField& lf, const DisparityMap& k, const DmParams& p) {
  if (!lf.grid.rectilinear())  // hexagonal or rotated (docs/hexagonal-and-rotated-grids.md)
    return general::render_dm(lf, k, p, false);
  const int M = dm_layout(lf.grid, k, p).M;
  const CellRegion r = resolve(lf.grid, p.region);
  ImageF out = ImageF::uninitialized(r.cols * M, r.rows * M, lf.image.channels());
  render_dm(lf, k, p, target_of(out));
  return out;
}

ImageF render_db(const LightField& lf, const DisparityMap& k, const DbParams& p) {
  if (!lf.grid.rectilinear())  // hexagonal or rotated (docs/hexagonal-and-rotated-grids.md)
    return general::render_db(lf, k, p, false);
  const int M = db_layout(lf.grid, k, p).M;
  const CellRegion r = resolve(lf.grid, p.region);
  ImageF out = ImageF::uninitialized(r.cols * M, r.rows * M, lf.image.channels());
  render_db(lf, k, p, target_of(out));
  return out;
}

}  // namespace lf
#endif  // HWY_ONCE
