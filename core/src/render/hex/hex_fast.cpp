// Fast hexagonal renderers (docs/hexagonal-and-rotated-grids.md 3-5): the
// functions of hex_reference.cpp computed in float from the stack's native
// samples, output rows in parallel, each pixel's owner found from its two or
// three candidate rows (its cell is the one containing it in each row).
// Compiled once per SIMD target and dispatched at run time. The order is
// required: the targets, then foreach_target (which re-includes this file
// once per target), then highway.
// clang-format off
#undef HWY_TARGET_INCLUDE
#define HWY_TARGET_INCLUDE "render/hex/hex_fast.cpp"
#include "render/simd_targets.hpp"
#include <hwy/foreach_target.h>
#include <hwy/highway.h>
// clang-format on
#include <tbb/parallel_for.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <type_traits>
#include <vector>

#include "render/hex/hex_render.hpp"
#include "render/row_lerp-inl.hpp"
#include "render/sample_access.hpp"

HWY_BEFORE_NAMESPACE();
namespace lf::hex {
namespace HWY_NAMESPACE {
namespace {

using detail::kUnit;
using detail::prefetch_block;
using detail::with_channels;
using detail::with_samples;
using lf::HWY_NAMESPACE::blend_rows;
using lf::HWY_NAMESPACE::gather_lerp;
using lf::HWY_NAMESPACE::kRowRoom;
using lf::HWY_NAMESPACE::load_as_float;
namespace hn = hwy::HWY_NAMESPACE;

// Output rows in parallel, 8 at a time (a row is a few microseconds of work).
template <class Body>
void parallel_rows(int rows, Body&& body) {
  tbb::parallel_for(tbb::blocked_range<int>(0, rows, 8), [&](const tbb::blocked_range<int>& r) {
    for (int y = r.begin(); y != r.end(); ++y) body(y);
  });
}

// The rows whose cells can own output row y (the nearest by cell centre and
// its neighbours), as HexRaster::owner searches them.
struct RowCandidates {
  int first = 0, last = -1;
  long dy2[3] = {};  // (2y + 1 - 2Y - P)^2 per candidate
};

RowCandidates row_candidates(const HexRaster& R, double rho, int y) {
  const int P = R.cell();
  const int guess = int(std::floor((y + 0.5 - P / 2.0) / (rho * P) + 0.5));
  RowCandidates c;
  c.first = std::max(0, std::min(R.rows() - 1, guess) - 1);
  c.last = std::min(R.rows() - 1, std::max(0, guess) + 1);
  for (int i = c.first; i <= c.last; ++i) {
    const long dy = 2L * y + 1 - 2L * R.cell_top(i) - P;
    c.dy2[i - c.first] = dy * dy;
  }
  return c;
}

// Owner of (x, y) among the candidate rows: in each row the cell holding x
// (clamped to the row), then the nearest centre, ties to the smaller i.
inline void owner_of(const HexRaster& R, const RowCandidates& c, int x, int& oi, int& oj) {
  const int P = R.cell();
  long best = std::numeric_limits<long>::max();
  for (int i = c.first; i <= c.last; ++i) {
    const int shift = R.cell_left(i, 0);
    int j = x >= shift ? (x - shift) / P : -1;
    j = std::clamp(j, 0, R.cols() - 1);
    const long dx = 2L * x + 1 - 2L * R.cell_left(i, j) - P;
    const long d = dx * dx + c.dy2[i - c.first];
    if (d < best) best = d, oi = i, oj = j;
  }
}

// Runs of output row y with one owner each: [x0, x1) owned by MI (i, j).
struct Run {
  int x0, x1, i, j;
};

// The owners of row y as runs. Away from the raster's ends the owners repeat
// with period P, one column further each period (every candidate row's cells
// do), so one period is searched and its runs repeated; the ends are searched
// pixel by pixel, where the rows' first and last cells are clamped.
void owner_runs(const HexRaster& R, const RowCandidates& c, std::vector<Run>& runs) {
  const int P = R.cell(), W = R.width();
  runs.clear();
  auto push = [&](int x, int i, int j) {
    if (!runs.empty() && runs.back().i == i && runs.back().j == j && runs.back().x1 == x)
      ++runs.back().x1;
    else
      runs.push_back({x, x + 1, i, j});
  };
  const int xa = P, xb = (R.cols() - 1) * P;  // no candidate row clamps its cell in [xa, xb)
  if (xb - xa < 2 * P) {
    for (int x = 0; x < W; ++x) {
      int i = 0, j = 0;
      owner_of(R, c, x, i, j);
      push(x, i, j);
    }
    return;
  }
  for (int x = 0; x < xa; ++x) {
    int i = 0, j = 0;
    owner_of(R, c, x, i, j);
    push(x, i, j);
  }
  // One period's runs at period 0, then repeated one column further per period.
  thread_local std::vector<Run> period;
  period.clear();
  for (int k = 0; k < P; ++k) {
    int i = 0, j = 0;
    owner_of(R, c, xa + k, i, j);
    if (!period.empty() && period.back().i == i && period.back().j == j)
      ++period.back().x1;
    else
      period.push_back({k, k + 1, i, j});
  }
  for (int base = xa, shift = 0; base < xb; base += P, ++shift)  // xb - xa is a multiple of P
    for (const Run& q : period) {
      const int i = q.i, j = q.j + shift;
      if (runs.back().i == i && runs.back().j == j && runs.back().x1 == base + q.x0)
        runs.back().x1 = base + q.x1;
      else
        runs.push_back({base + q.x0, base + q.x1, i, j});
    }
  for (int x = xb; x < W; ++x) {
    int i = 0, j = 0;
    owner_of(R, c, x, i, j);
    push(x, i, j);
  }
}

// The owner runs of every output row, each distinct pattern searched once:
// a row's runs depend only on its candidate rows' count, their (2y + 1 - 2Y
// - P)^2 and the stagger of the first (every other thing is the same in
// every row of cells), and repeat down the raster with the rows' indices
// moved; stored with i relative to the row's first candidate.
class OwnerPatterns {
 public:
  OwnerPatterns(const HexRaster& R, double rho)
      : first_(size_t(R.height())), index_(first_.size()) {
    std::vector<std::array<long, 5>> keys;
    std::vector<Run> runs;
    for (int y = 0; y < R.height(); ++y) {
      const RowCandidates c = row_candidates(R, rho, y);
      const std::array<long, 5> key{c.last - c.first, c.dy2[0], c.dy2[1], c.dy2[2],
                                    R.shifted(c.first)};
      first_[y] = c.first;
      const auto at = std::find(keys.begin(), keys.end(), key);
      if (at != keys.end()) {
        index_[y] = int(at - keys.begin());
        continue;
      }
      owner_runs(R, c, runs);
      for (Run& r : runs) r.i -= c.first;
      index_[y] = int(keys.size());
      keys.push_back(key);
      patterns_.push_back(runs);
    }
  }
  // Row y's runs, as owner_runs gives them.
  void runs_of(int y, std::vector<Run>& out) const {
    out = patterns_[index_[y]];
    for (Run& r : out) r.i += first_[y];
  }
  // The same without a copy (SSP): pattern(pattern_of(y)), i relative to
  // first_row(y). (DM keeps the copy: reading the pattern in place measured
  // 7 % slower there.)
  const std::vector<Run>& pattern(size_t k) const { return patterns_[k]; }
  size_t pattern_of(int y) const { return size_t(index_[y]); }
  int first_row(int y) const { return first_[y]; }

 private:
  std::vector<int> first_, index_;
  std::vector<std::vector<Run>> patterns_;
};

inline int mirror(int u, int n, bool flip) {
  return flip ? n - 1 - u : u;
}

}  // namespace

ImageF RenderSsp(const LightField& s, const Stagger& st, const SspParams& p) {
  validate(s.grid, p);
  const LensletGrid& g = s.grid;
  const int P = p.patch, C = s.image.channels(), w = g.mi_width(), h = g.mi_height();
  const int stride = s.image.width() * C;
  const BlockOrigin o = block_origin(g, p.view, P);
  const HexRaster R = raster(s, st, P);
  ImageF out = ImageF::uninitialized(R.width(), R.height(), C);
  with_samples(s.image, [&](const auto* samples) {
    using T = std::remove_cv_t<std::remove_pointer_t<decltype(samples)>>;
    const hn::ScalableTag<float> df;
    const int N = int(hn::Lanes(df));
    const auto unit = hn::Set(df, kUnit<T>);
    const T* end = samples + size_t(s.image.height()) * stride;
    const OwnerPatterns owners(R, st.rho);
    parallel_rows(R.height(), [&](int y) {
      // The row's pattern as it is (no copy): i relative to its first row of
      // cells, whose (at most three) MI rows and shifts are found once.
      const std::vector<Run>& runs = owners.pattern(owners.pattern_of(y));
      const int first = owners.first_row(y);
      const T* mi_rows[3] = {};
      int shift[3] = {};
      for (int rel = 0; rel < 3 && first + rel < R.rows(); ++rel) {
        const int i = first + rel;
        const int r = std::clamp(o.row + mirror(y - R.cell_top(i), P, p.view.flip), 0, h - 1);
        mi_rows[rel] = samples + size_t(i * h + r) * stride;
        shift[rel] = R.cell_left(i, 0);
      }
      auto mi_row_of = [&](const Run& run) { return mi_rows[run.i] + size_t(run.j) * w * C; };
      float* row = &out.at(0, y, 0);
      // The last run ends the row: its copy must not pass it (another row).
      const int row_end = runs.empty() ? 0 : runs.back().x0 * C;
      for (size_t q = 0; q < runs.size(); ++q) {
        const Run& run = runs[q];
        const T* mi_row = mi_row_of(run);
        // The next run's MI row, while this one is copied: the runs alternate
        // between rows of MIs, which the hardware prefetchers do not follow.
        if (q + 1 < runs.size()) prefetch_block(mi_row_of(runs[q + 1]), stride, 1, w * C);
        const int left = run.j * P + shift[run.i];  // R.cell_left
        const int c0 = o.col + run.x0 - left, c1 = o.col + run.x1 - 1 - left;
        if (!p.view.flip && c0 >= 0 && c1 < w) {  // one contiguous stretch of the MI row
          const T* src = mi_row + size_t(c0) * C;
          float* dst = row + size_t(run.x0) * C;
          const int n = (run.x1 - run.x0) * C, padded = (n + N - 1) / N * N;
          // Whole vectors where the copy may run past the run (into the next
          // runs of this row, written after it) and the read stays in the image.
          if (run.x0 * C + padded <= row_end && src + padded <= end) {
            for (int k = 0; k < padded; k += N)
              hn::StoreU(hn::Mul(load_as_float(df, src + k), unit), df, dst + k);
            continue;
          }
          for (int k = 0; k < n; ++k) dst[k] = src[k] * kUnit<T>;
          continue;
        }
        for (int x = run.x0; x < run.x1; ++x) {
          const int c = std::clamp(o.col + mirror(x - left, P, p.view.flip), 0, w - 1);
          for (int ch = 0; ch < C; ++ch) row[x * C + ch] = mi_row[c * C + ch] * kUnit<T>;
        }
      }
    });
  });
  return out;
}

namespace {

// Bilinear read of MI (i, j) at fractional (r, c) clamped to its block, in
// float from native samples.
template <class T>
inline void bilinear(const T* samples, int stride, int C, int w, int h, int i, int j, double r,
                     double c, float* dst) {
  r = std::clamp(r, 0.0, double(h - 1));
  c = std::clamp(c, 0.0, double(w - 1));
  const int r0 = int(r), c0 = int(c), r1 = std::min(r0 + 1, h - 1), c1 = std::min(c0 + 1, w - 1);
  const float tr = float(r - r0), tc = float(c - c0);
  const T* a = samples + size_t(i * h + r0) * stride + size_t(j * w) * C;
  const T* b = samples + size_t(i * h + r1) * stride + size_t(j * w) * C;
  for (int ch = 0; ch < C; ++ch) {
    const float top = a[c0 * C + ch] + tc * (float(a[c1 * C + ch]) - a[c0 * C + ch]);
    const float bottom = b[c0 * C + ch] + tc * (float(b[c1 * C + ch]) - b[c0 * C + ch]);
    dst[ch] = (top + tr * (bottom - top)) * kUnit<T>;
  }
}

// The largest E (section 4) for which the weights exp(-E) themselves, not
// renormalised to the largest, stay normal floats with room for a sum: then
// every window pixel can be added with its own weight, the windows of a row
// at a time; beyond it each pixel finds its E_min first (blend_exact).
constexpr double kDirectWeights = 60;

// dst[k] += w[k] src[k] scale, w[k] = a wx[k], for k in [k0, k1): whole
// vectors, the last one masked. Multiply, then add (no FMA: targets without
// one would round twice, and every target must agree). wx has a vector of
// room past k1; src may be read up to `readable` samples (an MI row of the
// image: up to the image's end) and dst up to `dst_readable` floats (an
// output row: up to the output's end). Only where the last vector would
// pass either is the tail added sample by sample (the same operations).
template <class S>
inline void add_weighted(const S* HWY_RESTRICT src, size_t readable, float scale,
                         const float* HWY_RESTRICT wx, float a, float* HWY_RESTRICT dst,
                         size_t dst_readable, int k0, int k1) {
  const hn::ScalableTag<float> df;
  const int N = int(hn::Lanes(df));
  const auto va = hn::Set(df, a), vs = hn::Set(df, scale);
  // The sample times scale; scale 1 (rows already in 0..1) multiplies exactly, so skip it.
  const bool unit = scale == 1.f;
  auto load = [&](const S* p) {
    const auto v = load_as_float(df, p);
    return unit ? v : hn::Mul(v, vs);
  };
  int k = k0;
  for (; k + N <= k1; k += N) {
    const auto w = hn::Mul(va, hn::LoadU(df, wx + k));
    hn::StoreU(hn::Add(hn::Mul(w, load(src + k)), hn::LoadU(df, dst + k)), df, dst + k);
  }
  if (k >= k1) return;
  if (size_t(k) + size_t(N) <= readable && size_t(k) + size_t(N) <= dst_readable) {
    // Lanes past k1 are read but never stored.
    const auto m = hn::FirstN(df, size_t(k1 - k));
    const auto w = hn::Mul(va, hn::LoadU(df, wx + k));
    hn::BlendedStore(hn::Add(hn::Mul(w, load(src + k)), hn::LoadU(df, dst + k)), m, df, dst + k);
    return;
  }
  for (; k < k1; ++k) {
    const float w = a * wx[k], v = unit ? float(src[k]) : float(src[k]) * scale;
    dst[k] = w * v + dst[k];
  }
}

// Window pixels of one MI row: `row(i, j, u, span, add)` gives window row u
// of MI (i, j) as add(src, scale, readable) with src[v * C + ch] * scale the
// normalised window pixel (v, ch), v in 0..size-1, and `readable` samples of
// src that may be read: native samples straight from the MI where they lie in
// one run, else a float row it filled in span (size * C samples and kRowRoom
// of room).
// Weights exp(-E) = exp(-ey) exp(-ex), the values summed in float per output row; a
// pixel no window reaches reads its owner's window where it would lie.
template <class Row, class Read>
void blend_direct(const LightField& s, const Stagger& st, int cell, int size, double sigma_x,
                  double sigma_y, ImageF& out, Row row, Read read) {
  const HexRaster R = raster(s, st, cell);
  const int m = (size - 1) / 2, C = s.image.channels(), half = (cell - 1) / 2, W = R.width();
  const double ky = 1 / (2 * sigma_y * sigma_y), kx = 1 / (2 * sigma_x * sigma_x);
  const size_t room = hn::MaxLanes(hn::ScalableTag<float>());
  std::vector<float> wy(static_cast<size_t>(size)), wx(static_cast<size_t>(size) * C + room);
  for (int u = 0; u < size; ++u) wy[u] = float(std::exp(-double(long(u - m) * (u - m)) * ky));
  for (int v = 0; v < size; ++v)
    for (int ch = 0; ch < C; ++ch)
      wx[size_t(v) * C + ch] = float(std::exp(-double(long(v - m) * (v - m)) * kx));
  // The weights reaching a pixel are a product of rows and columns of windows
  // per class of MI rows (shifted or not: their cells share the columns), so
  // their sum is sum over the classes of (wy of the class's rows reaching y)
  // times column_sum[class][x]: computed so once per output row, not added
  // up per window pixel.
  std::vector<float> column_sum[2];
  for (int i = 0; i < std::min(2, R.rows()); ++i) {
    std::vector<float>& cs = column_sum[R.shifted(i)];
    cs.assign(size_t(W) * C + room, 0.f);
    for (int j = 0; j < R.cols(); ++j) {
      const int x0 = R.cell_left(i, j) + half - m;
      for (int v = std::max(0, -x0); v < std::min(size, W - x0); ++v)
        for (int ch = 0; ch < C; ++ch) cs[size_t(x0 + v) * C + ch] += wx[size_t(v) * C + ch];
    }
  }
  for (std::vector<float>& cs : column_sum)
    if (cs.empty()) cs.assign(size_t(W) * C + room, 0.f);  // a class no row has
  // The columns no window reaches in an output row, by which classes have a
  // row reaching it (bit c: class c does): the pixels that read their owner.
  std::vector<int> unreached[4];
  for (int reaching = 0; reaching < 4; ++reaching)
    for (int x = 0; x < W; ++x) {
      const bool by0 = (reaching & 1) && column_sum[0][size_t(x) * C] > 0;
      const bool by1 = (reaching & 2) && column_sum[1][size_t(x) * C] > 0;
      if (!by0 && !by1) unreached[reaching].push_back(x);
    }
  out = ImageF::uninitialized(R.width(), R.height(), C);
  const int reach_rows = int(std::ceil(m / (st.rho * cell))) + 2;
  parallel_rows(R.height(), [&](int y) {
    thread_local std::vector<float> span;
    span.resize(size_t(size) * C + kRowRoom);
    // The window rows are added up in the output row itself (it stays in the
    // caches while they are), then divided by their weights in place.
    float* __restrict o = &out.at(0, y, 0);
    const float* out_end = out.pixels.data() + out.pixels.size();
    std::fill(o, o + size_t(W) * C, 0.f);
    const int guess = int(std::floor((y + 0.5 - cell / 2.0) / (st.rho * cell) + 0.5));
    const int i0 = std::max(0, guess - reach_rows), i1 = std::min(R.rows() - 1, guess + reach_rows);
    float row_sum[2] = {0.f, 0.f};  // wy of each class's rows reaching y
    for (int i = i0; i <= i1; ++i) {
      const int u = y - R.cell_top(i) - half + m;
      if (u < 0 || u >= size) continue;
      const float a = wy[u];
      row_sum[R.shifted(i)] += a;
      for (int j = 0; j < R.cols(); ++j) {
        const int x0 = R.cell_left(i, j) + half - m;  // window pixel v = 0
        const int v0 = std::max(0, -x0), v1 = std::min(size, W - x0);
        if (v0 >= v1) continue;
        row(i, j, u, span.data(), [&](const auto* src, float scale, size_t readable) {
          // dst[k] for k in [v0 C, v1 C) is o[x0 C + k]: offset so that it stays in the row.
          const ptrdiff_t first = ptrdiff_t(x0 + v0) * C;
          add_weighted(src + size_t(v0) * C, readable - size_t(v0) * C, scale,
                       wx.data() + size_t(v0) * C, a, o + first, size_t(out_end - (o + first)), 0,
                       (v1 - v0) * C);
        });
      }
    }
    const float* __restrict c0 = column_sum[0].data();
    const float* __restrict c1 = column_sum[1].data();
    const float a0 = row_sum[0], a1 = row_sum[1];
    for (int k = 0; k < W * C; ++k) {
      const float weights = a0 * c0[k] + a1 * c1[k];
      o[k] = weights > 0 ? o[k] / weights : 0.f;
    }
    for (int x : unreached[(a0 > 0 ? 1 : 0) + (a1 > 0 ? 2 : 0)]) {
      int oi = 0, oj = 0;
      owner_of(R, row_candidates(R, st.rho, y), x, oi, oj);
      read(oi, oj, y - R.cell_top(oi) - half + m, x - R.cell_left(oi, oj) - half + m, o + x * C);
    }
  });
}

// SSPB and DB (section 4) per output pixel: the windows of the rows and
// columns around it, weights exp(E_min - E), the owner's window where none
// reaches. `read(i, j, u, v, float* dst)` gives window pixel (u, v) of MI (i, j).
template <class Read>
void blend_exact(const LightField& s, const Stagger& st, int cell, int size, double sigma_x,
                 double sigma_y, ImageF& out, Read read) {
  const HexRaster R = raster(s, st, cell);
  const int m = (size - 1) / 2, C = s.image.channels(), half = (cell - 1) / 2;
  const int reach_rows = int(std::ceil(m / (st.rho * cell))) + 2, reach_cols = m / cell + 2;
  const double ky = 1 / (2 * sigma_y * sigma_y), kx = 1 / (2 * sigma_x * sigma_x);
  out = ImageF::uninitialized(R.width(), R.height(), C);
  parallel_rows(R.height(), [&](int y) {
    const int guess = int(std::floor((y + 0.5 - cell / 2.0) / (st.rho * cell) + 0.5));
    const int i0 = std::max(0, guess - reach_rows), i1 = std::min(R.rows() - 1, guess + reach_rows);
    struct Hit {
      int i, j, u, v;
      double e;
    };
    std::vector<Hit> hits;
    std::vector<float> value(static_cast<size_t>(C), 0.f);
    for (int x = 0; x < R.width(); ++x) {
      hits.clear();
      double emin = std::numeric_limits<double>::infinity();
      for (int i = i0; i <= i1; ++i) {
        const int u = y - R.cell_top(i) - half + m;
        if (u < 0 || u >= size) continue;
        const double ey = double(long(u - m) * (u - m)) * ky;
        const int shift = R.cell_left(i, 0), base = (x - shift) / cell;
        for (int j = std::max(0, base - reach_cols); j <= std::min(R.cols() - 1, base + reach_cols);
             ++j) {
          const int v = x - R.cell_left(i, j) - half + m;
          if (v < 0 || v >= size) continue;
          const double e = ey + double(long(v - m) * (v - m)) * kx;
          hits.push_back({i, j, u, v, e});
          emin = std::min(emin, e);
        }
      }
      float* dst = &out.at(x, y, 0);
      if (hits.empty()) {
        int i = 0, j = 0;
        owner_of(R, row_candidates(R, st.rho, y), x, i, j);
        read(i, j, y - R.cell_top(i) - half + m, x - R.cell_left(i, j) - half + m, dst);
        continue;
      }
      double acc[4] = {}, wsum = 0;
      for (const Hit& hit : hits) {
        const double wgt = hit.e == emin ? 1.0 : std::exp(emin - hit.e);
        if (wgt == 0) continue;
        read(hit.i, hit.j, hit.u, hit.v, value.data());
        for (int ch = 0; ch < C; ++ch) acc[ch] += wgt * value[ch];
        wsum += wgt;
      }
      for (int ch = 0; ch < C; ++ch) dst[ch] = float(acc[ch] / wsum);
    }
  });
}

// The direct weights when the window's largest E allows them, else the exact rule.
template <class Row, class Read>
void blend(const LightField& s, const Stagger& st, int cell, int size, double sigma_x,
           double sigma_y, ImageF& out, Row row, Read read) {
  const int m = (size - 1) / 2;
  const double emax = double(m) * m * (1 / (2 * sigma_y * sigma_y) + 1 / (2 * sigma_x * sigma_x));
  if (emax <= kDirectWeights)
    blend_direct(s, st, cell, size, sigma_x, sigma_y, out, row, read);
  else
    blend_exact(s, st, cell, size, sigma_x, sigma_y, out, read);
}

}  // namespace

ImageF RenderSspb(const LightField& s, const Stagger& st, const SspbParams& params) {
  const SspbParams p = resolve(s.grid, params);
  const LensletGrid& g = s.grid;
  const int W = p.window, C = s.image.channels(), w = g.mi_width(), h = g.mi_height();
  const int stride = s.image.width() * C;
  const BlockOrigin o = block_origin(g, p.view, W);
  // Window column v reads MI column cols[v] (mirrored, clamped): the same for every MI.
  std::vector<int> cols(static_cast<size_t>(W));
  for (int v = 0; v < W; ++v) cols[v] = std::clamp(o.col + mirror(v, W, p.view.flip), 0, w - 1) * C;
  bool contiguous = true;  // unflipped and inside the MI: one run of the MI row
  for (int v = 1; v < W; ++v) contiguous = contiguous && cols[v] == cols[0] + v * C;
  ImageF out;
  with_samples(s.image, [&](const auto* samples) {
    using T = std::remove_cv_t<std::remove_pointer_t<decltype(samples)>>;
    const T* end = samples + size_t(s.image.height()) * stride;
    auto mi_row = [&](int i, int j, int u) {
      const int r = std::clamp(o.row + mirror(u, W, p.view.flip), 0, h - 1);
      return samples + size_t(i * h + r) * stride + size_t(j * w) * C;
    };
    blend(
        s, st, p.patch, W, p.sigma_x, p.sigma_y, out,
        [&](int i, int j, int u, float* __restrict span, auto&& add) {
          const T* __restrict src = mi_row(i, j, u);
          if (contiguous) {
            // The next output row reads the next MI row: ask for it now (the
            // hardware prefetchers lose the MI rows' gaps at each page).
            if (u + 1 < W) prefetch_block(mi_row(i, j, u + 1) + cols[0], stride, 1, W * C);
            return add(src + cols[0], kUnit<T>, size_t(end - (src + cols[0])));
          }
          for (int v = 0; v < W; ++v)
            for (int ch = 0; ch < C; ++ch) span[v * C + ch] = src[cols[v] + ch] * kUnit<T>;
          add(static_cast<const float*>(span), 1.f, size_t(W) * C + kRowRoom);
        },
        [&](int i, int j, int u, int v, float* dst) {
          const int c = std::clamp(o.col + mirror(v, W, p.view.flip), 0, w - 1);
          const T* src = mi_row(i, j, u) + size_t(c) * C;
          for (int ch = 0; ch < C; ++ch) dst[ch] = src[ch] * kUnit<T>;
        });
  });
  return out;
}

namespace {

// Where a bilinear read at MI row (or column) `pos` reads, clamped to the
// block of n as bilinear() does: samples lo, hi and hi's weight.
struct Tap {
  int lo = 0, hi = 0;
  float t = 0;
};
inline Tap tap_at(double pos, int n) {
  const double r = std::clamp(pos, 0.0, double(n - 1));
  Tap t;
  t.lo = int(r);
  t.hi = std::min(t.lo + 1, n - 1);
  t.t = float(r - t.lo);
  return t;
}
// Window pixel u of a Wn -> S resize (section 5), flipped, from `origin`.
std::vector<Tap> window_taps(int Wn, int S, int origin, int n, bool flip) {
  std::vector<Tap> taps(static_cast<size_t>(S));
  for (int u = 0; u < S; ++u) {
    double su = (u + 0.5) * Wn / S - 0.5;
    if (flip) su = Wn - 1 - su;
    taps[u] = tap_at(origin + su, n);
  }
  return taps;
}

}  // namespace

// A resize along a row as sample indices into one interleaved MI row of C
// channels: out[k] = f[lo[k]] + t[k] (f[hi[k]] - f[lo[k]]), k = v * C + ch,
// reading samples first .. last - 1 of the row.
struct Gather {
  std::vector<int> lo, hi;
  std::vector<float> t;
  int first = 0, last = 0;
};

Gather gather_of(const std::vector<Tap>& taps, int C) {
  Gather g;
  g.first = std::numeric_limits<int>::max();
  for (size_t v = 0; v < taps.size(); ++v)
    for (int ch = 0; ch < C; ++ch) {
      g.lo.push_back(taps[v].lo * C + ch);
      g.hi.push_back(taps[v].hi * C + ch);
      g.t.push_back(taps[v].t);
      g.first = std::min(g.first, taps[v].lo * C + ch);
      g.last = std::max(g.last, taps[v].hi * C + ch + 1);
    }
  return g;
}

ImageF RenderDm(const LightField& s, const Stagger& st, const DisparityMap& k, const DmParams& p) {
  const DmLayout L = dm_layout(s.grid, k, p);
  const LensletGrid& g = s.grid;
  const int M = L.M, C = s.image.channels(), w = g.mi_width(), h = g.mi_height();
  const int stride = s.image.width() * C;
  const HexRaster R = raster(s, st, M);
  // Column taps of every patch size for cell offsets v in -2M .. 3M - 1 (a
  // run's pixels lie there; further ones, not expected, are computed).
  int largest = 0;
  for (int n : L.patch) largest = std::max(largest, n);
  const int lo = -2 * M, span = 5 * M;
  std::vector<std::vector<Tap>> col_taps(size_t(largest) + 1);
  auto column_tap = [&](int P, int v) {
    const BlockOrigin o = block_origin(g, p.view, P);
    double sv = (v + 0.5) * P / M - 0.5;
    if (p.view.flip) sv = P - 1 - sv;
    return tap_at(o.col + sv, w);
  };
  std::vector<BlockOrigin> origins(size_t(largest) + 1);
  std::vector<Gather> col_gathers(size_t(largest) + 1);  // col_taps as sample indices
  for (int P : L.patch) {
    if (!col_taps[P].empty()) continue;
    origins[P] = block_origin(g, p.view, P);
    col_taps[P].resize(size_t(span));
    for (int v = lo; v < lo + span; ++v) col_taps[P][v - lo] = column_tap(P, v);
    col_gathers[P] = gather_of(col_taps[P], C);
  }
  ImageF out = ImageF::uninitialized(R.width(), R.height(), C);
  with_samples(s.image, [&](const auto* samples) {
    using T = std::remove_cv_t<std::remove_pointer_t<decltype(samples)>>;
    const T* end = samples + size_t(s.image.height()) * stride;
    const OwnerPatterns owners(R, st.rho);
    parallel_rows(R.height(), [&](int y) {
      thread_local std::vector<Run> runs;
      const RowCandidates rc = row_candidates(R, st.rho, y);
      owners.runs_of(y, runs);
      // Per candidate row and patch size: the row taps (lazily), and the
      // row's shift; so a run costs a few lookups.
      thread_local std::vector<Tap> row_tap;
      thread_local std::vector<char> have;
      const size_t sizes = size_t(largest) + 1;
      row_tap.resize(3 * sizes);
      have.assign(3 * sizes, 0);
      int shift[3] = {};
      for (int i = rc.first; i <= rc.last; ++i) shift[i - rc.first] = R.cell_left(i, 0);
      float* row = &out.at(0, y, 0);
      auto tap_of = [&](const Run& run) {  // the run's row tap, computed once per slot
        const int P = L.patch[size_t(run.i) * g.cols() + run.j], ci = run.i - rc.first;
        const size_t slot = size_t(ci) * sizes + P;
        if (!have[slot]) {
          double su = (y - R.cell_top(run.i) + 0.5) * P / M - 0.5;
          if (p.view.flip) su = P - 1 - su;
          row_tap[slot] = tap_at(origins[P].row + su, h);
          have[slot] = 1;
        }
        return row_tap[slot];
      };
      for (size_t k = 0; k < runs.size(); ++k) {
        const Run& run = runs[k];
        const int P = L.patch[size_t(run.i) * g.cols() + run.j], ci = run.i - rc.first;
        const Tap rt = tap_of(run);
        if (k + 1 < runs.size()) {  // the next run's two MI rows, while this one is resized
          const Run& nx = runs[k + 1];
          const Tap nt = tap_of(nx);
          const T* base = samples + size_t(nx.j * w) * C;
          prefetch_block(base + size_t(nx.i * h + nt.lo) * stride, stride, 1, w * C);
          prefetch_block(base + size_t(nx.i * h + nt.hi) * stride, stride, 1, w * C);
        }
        const T* a = samples + size_t(run.i * h + rt.lo) * stride + size_t(run.j * w) * C;
        const T* b = samples + size_t(run.i * h + rt.hi) * stride + size_t(run.j * w) * C;
        const int left = run.j * M + shift[ci];
        const int v0 = run.x0 - left, v1 = run.x1 - left;  // the run's cell offsets [v0, v1)
        if (v0 >= lo && v1 <= lo + span) {
          // The two MI rows blended once over the columns the run reads (the
          // taps move monotonically with v), then resized along the row
          // through the gather indices, as DB does.
          const Tap *first = &col_taps[P][v0 - lo], *last = &col_taps[P][v1 - 1 - lo];
          const int q0 = std::min(first->lo, last->lo) * C,
                    q1 = (std::max(first->hi, last->hi) + 1) * C;
          thread_local std::vector<float> blended;
          blended.resize(size_t(w) * C + kRowRoom);
          blend_rows(a, b, rt.t, kUnit<T>, blended.data(), q0, q1, end);
          const float* f = blended.data();
          const Gather& gx = col_gathers[P];
          const size_t k0 = size_t(v0 - lo) * C;
          gather_lerp(f, blended.size(), gx.lo.data() + k0, gx.hi.data() + k0, gx.t.data() + k0,
                      row + size_t(run.x0) * C, 0, size_t(v1 - v0) * C);
          continue;
        }
        const Tap* taps = col_taps[P].data() - lo;
        with_channels(C, [&](auto channels) {
          constexpr int Cn = decltype(channels)::value;
          for (int x = run.x0; x < run.x1; ++x) {
            const int v = x - left;
            const Tap ct = v >= lo && v < lo + span ? taps[v] : column_tap(P, v);
            const int c0 = ct.lo * Cn, c1 = ct.hi * Cn;
            for (int ch = 0; ch < Cn; ++ch) {
              const float top = a[c0 + ch] + ct.t * (float(a[c1 + ch]) - a[c0 + ch]);
              const float bottom = b[c0 + ch] + ct.t * (float(b[c1 + ch]) - b[c0 + ch]);
              row[x * Cn + ch] = (top + rt.t * (bottom - top)) * kUnit<T>;
            }
          }
        });
      }
    });
  });
  return out;
}

ImageF RenderDb(const LightField& s, const Stagger& st, const DisparityMap& k, const DbParams& p) {
  const DbLayout L = db_layout(s.grid, k, p);
  const LensletGrid& g = s.grid;
  const int S = L.S, C = s.image.channels(), w = g.mi_width(), h = g.mi_height();
  const int stride = s.image.width() * C;
  // The row and column taps of every window size the map uses.
  int largest = 0;
  for (int n : L.window) largest = std::max(largest, n);
  std::vector<std::vector<Tap>> row_taps(size_t(largest) + 1);
  std::vector<Gather> gathers(size_t(largest) + 1);
  for (int n : L.window) {
    if (!row_taps[n].empty()) continue;
    const BlockOrigin o = block_origin(g, p.view, n);
    row_taps[n] = window_taps(n, S, o.row, h, p.view.flip);
    gathers[n] = gather_of(window_taps(n, S, o.col, w, p.view.flip), C);
  }
  ImageF out;
  with_samples(s.image, [&](const auto* samples) {
    using T = std::remove_cv_t<std::remove_pointer_t<decltype(samples)>>;
    const T* end = samples + size_t(s.image.height()) * stride;
    blend(
        s, st, L.M, S, p.sigma_x, p.sigma_y, out,
        [&](int i, int j, int u, float* span, auto&& add) {
          const int Wn = L.window[size_t(i) * g.cols() + j];
          const Tap& rt = row_taps[Wn][u];
          const T* __restrict a = samples + size_t(i * h + rt.lo) * stride + size_t(j * w) * C;
          const T* __restrict b = samples + size_t(i * h + rt.hi) * stride + size_t(j * w) * C;
          // The two MI rows blended once over the columns the window reads,
          // then resized along the row through the gather indices.
          const Gather& gx = gathers[Wn];
          if (j + 1 < g.cols()) {  // the next MI's two rows: its window's size picks them
            const int Wn1 = L.window[size_t(i) * g.cols() + j + 1];
            const Tap& r1 = row_taps[Wn1][u];
            const Gather& g1 = gathers[Wn1];
            const T* next = samples + size_t((j + 1) * w) * C + g1.first;
            prefetch_block(next + size_t(i * h + r1.lo) * stride, stride, 1, g1.last - g1.first);
            prefetch_block(next + size_t(i * h + r1.hi) * stride, stride, 1, g1.last - g1.first);
          }
          thread_local std::vector<float> blended;
          blended.resize(size_t(w) * C + kRowRoom);
          blend_rows(a, b, rt.t, kUnit<T>, blended.data(), gx.first, gx.last, end);
          gather_lerp(blended.data(), blended.size(), gx.lo.data(), gx.hi.data(), gx.t.data(), span,
                      0, size_t(S) * C);
          add(static_cast<const float*>(span), 1.f, size_t(S) * C + kRowRoom);
        },
        [&](int i, int j, int u, int v, float* dst) {
          const int Wn = L.window[size_t(i) * g.cols() + j];
          const BlockOrigin o = block_origin(g, p.view, Wn);
          double su = (u + 0.5) * Wn / S - 0.5, sv = (v + 0.5) * Wn / S - 0.5;
          if (p.view.flip) su = Wn - 1 - su, sv = Wn - 1 - sv;
          bilinear(samples, stride, C, w, h, i, j, o.row + su, o.col + sv, dst);
        });
  });
  return out;
}

}  // namespace HWY_NAMESPACE
}  // namespace lf::hex
HWY_AFTER_NAMESPACE();

#if HWY_ONCE
namespace lf::hex {

HWY_EXPORT(RenderSsp);
HWY_EXPORT(RenderSspb);
HWY_EXPORT(RenderDm);
HWY_EXPORT(RenderDb);

ImageF render_ssp(const LightField& s, const Stagger& st, const SspParams& p) {
  return HWY_DYNAMIC_DISPATCH(RenderSsp)(s, st, p);
}
ImageF render_sspb(const LightField& s, const Stagger& st, const SspbParams& p) {
  return HWY_DYNAMIC_DISPATCH(RenderSspb)(s, st, p);
}
ImageF render_dm(const LightField& s, const Stagger& st, const DisparityMap& k, const DmParams& p) {
  return HWY_DYNAMIC_DISPATCH(RenderDm)(s, st, k, p);
}
ImageF render_db(const LightField& s, const Stagger& st, const DisparityMap& k, const DbParams& p) {
  return HWY_DYNAMIC_DISPATCH(RenderDb)(s, st, k, p);
}

}  // namespace lf::hex
#endif  // HWY_ONCE
