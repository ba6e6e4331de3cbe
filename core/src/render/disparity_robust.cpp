// Fast robust estimation (docs/robust-estimator.md): the function of
// reference/disparity_robust_ref.cpp with the same exact integers, but
//  - the image is read in row order (what the prefetcher follows): first the
//    flat-field MIs' crosses, then, per MI row, the windows its neighbours'
//    candidates cover (the left and right neighbours' rows across the block,
//    the top and bottom ones' columns down it), as planar lines of working
//    samples in a small per-thread buffer;
//  - per neighbour, the weighted sums of eight candidates are accumulated at
//    once in registers (the block's pixels in the inner loop, those of weight
//    0 skipped), in 32-bit integers where the bounds allow;
//  - the weights of 8-bit images come from a table over every delta;
//  - textureless MIs (omega == 0) evaluate no candidate (section 5), and the
//    coarse pass, the bound and SGM are the shared ones (sections 6-8).
#include <tbb/enumerable_thread_specific.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <array>
#include <cstdlib>
#include <limits>
#include <type_traits>

#include "lfview/render/disparity.hpp"
#include "render/disparity_robust_common.hpp"
#include "render/general_grid.hpp"
#include "render/sample_access.hpp"

namespace lf {
namespace {

using detail::NeighbourSearch;

constexpr int kLanes = 8;  // candidate positions accumulated together

// The hot loop: the weighted sums of kLanes candidates starting at `first`
// on lines laid out as line(f, ch) = lines + (f * Cc + ch) * stride. Compiled
// for AVX2 too and chosen at run time (GCC; clang 14, which builds the
// sanitizer and fuzz builds, has no target_clones on templates).
#if defined(__clang__)
#define LFVIEW_AVX2_CLONES
#else
#define LFVIEW_AVX2_CLONES __attribute__((target_clones("avx2", "default")))
#endif
template <class L, class Q, int Cc, class Acc>
LFVIEW_AVX2_CLONES void accumulate(const L* __restrict lines, const Q* __restrict squares,
                                   int stride, const int* __restrict w, const Acc* __restrict wa,
                                   int B, bool horizontal, int first, Acc* __restrict ac,
                                   Acc* __restrict c, Acc* __restrict cc) {
  Acc sac[kLanes] = {}, sc[Cc][kLanes] = {}, scc[kLanes] = {};
  for (int u = 0; u < B; ++u)
    for (int v = 0; v < B; ++v) {
      const Acc wt = w[u * B + v];
      if (wt == 0) continue;
      const int f = horizontal ? u : v, shift = horizontal ? v : u;
      const Q* q = squares + f * stride + first + shift;
      for (int t = 0; t < kLanes; ++t) scc[t] += wt * Acc(q[t]);
      for (int ch = 0; ch < Cc; ++ch) {
        const L* l = lines + (f * Cc + ch) * stride + first + shift;
        const Acc a = wa[(u * B + v) * Cc + ch];
        for (int t = 0; t < kLanes; ++t) {
          const Acc x = l[t];
          sac[t] += a * x;
          sc[ch][t] += wt * x;
        }
      }
    }
  for (int t = 0; t < kLanes; ++t) {
    ac[t] = sac[t], cc[t] = scc[t];
    for (int ch = 0; ch < Cc; ++ch) c[ch * kLanes + t] = sc[ch][t];
  }
}

// Acc holds the weighted sums of section 4, Wide the products of its
// cov/va/vc (each chosen wide enough for the block).
template <class T, int C, int Cc, class Acc, class Wide>
class RobustMatcher {
  using Q = Acc;  // sum over the channels of a working sample squared

 public:
  RobustMatcher(const LightField& lf, const DisparityGeometry& geo, const T* samples, bool skip)
      : skip_(skip),
        g_(lf.grid),
        geo_(geo),
        samples_(samples),
        stride_(size_t(lf.image.width()) * C),
        searches_(detail::neighbour_searches(lf.grid, geo, lf.flip)) {
    for (int i = 0; i < g_.rows(); ++i) top_.push_back(size_t(g_.mi_top(i)) * stride_);
    for (int j = 0; j < g_.cols(); ++j) left_.push_back(size_t(g_.mi_left(j)) * C);
    flat_field();
    if (sizeof(T) == 1) {
      weight_table_.resize(Cc * 255 + 1);
      for (size_t d = 0; d < weight_table_.size(); ++d)
        weight_table_[d] = detail::support_weight(int64_t(d), kMaxv);
    }
  }
  int D() const { return detail::robust_max_disparity(searches_); }

  // detail::RobustRowTerms for MI row i.
  void row_terms(int i, int lo, int hi, const std::function<bool(int)>& want, double* out,
                 double* omega) const {
    const int cols = g_.cols(), n = hi - lo + 1;
    Scratch& s = scratch_.local();
    // Which windows are needed: those of the neighbours of the wanted MIs
    // that have texture (a textureless MI costs no search, section 5).
    s.needed.assign(size_t(4) * cols, 0);
    for (int j = 0; j < cols; ++j) {
      if (!want(j)) continue;
      omega[j] = texture(i, j);
      if (omega[j] == 0 && skip_) continue;
      for (int k = 0; k < 4; ++k) {
        const NeighbourSearch& nb = searches_[k];
        const int ni = i + nb.di, nj = j + nb.dj;
        if (ni >= 0 && ni < g_.rows() && nj >= 0 && nj < cols) s.needed[size_t(k) * cols + nj] = 1;
      }
    }
    for (int k = 0; k < 4; ++k) gather(s, k, i + searches_[k].di, lo, hi);
    for (int j = 0; j < cols; ++j)
      if (want(j)) data_term(s, i, j, omega[j], lo, hi, out + size_t(j) * n);
  }

 private:
  static constexpr int64_t kMaxv = sizeof(T) == 2 ? 65535 : 255;

  // Where a neighbour's candidates lie on lines of its window: candidate k
  // starts at position k; d = lo + k when the search runs forwards, dhi - k
  // when it runs backwards. The window starts at `first` along the search
  // axis and holds `len` positions (a whole number of kLanes groups plus the
  // block; what lies past the MI reads as 0).
  struct Window {
    int dhi = -1, nk = 0, groups = 0, first = 0, len = 0, inside = 0;
  };
  Window window(const NeighbourSearch& n, int lo, int hi) const {
    Window w;
    w.dhi = std::min(hi, n.limit);
    if (w.dhi < lo) return w;
    w.nk = w.dhi - lo + 1, w.groups = (w.nk + kLanes - 1) / kLanes;
    w.first = n.step > 0 ? n.ref + lo : n.ref - w.dhi;
    w.len = w.groups * kLanes + geo_.block - 1;
    w.inside = std::min(w.len, (n.horizontal ? g_.mi_width() : g_.mi_height()) - w.first);
    return w;
  }

  struct Scratch {
    std::vector<uint8_t> needed;  // [role][j]
    std::vector<T> lines[4];      // per role: [j][f][ch][len]
    std::vector<Q> squares[4];    // per role: [j][f][len], the sum over ch of lines^2
    std::vector<int> w;
    std::vector<Acc> wa, ac, c, cc;
  };

  const T* mi(int i, int j) const { return samples_ + top_[i] + left_[j]; }
  int64_t gain(int r, int c) const { return gain_[size_t(r) * g_.mi_width() + c]; }

  // Section 2 over the flat-field MIs' crosses, in row order.
  void flat_field() {
    const int w = g_.mi_width(), h = g_.mi_height(), rows = g_.rows(), cols = g_.cols();
    tbb::enumerable_thread_specific<std::vector<int64_t>> sums(
        [&] { return std::vector<int64_t>(size_t(w) * h, 0); });
    tbb::parallel_for(0, rows, [&](int i) {
      std::vector<int64_t>* f = nullptr;
      for (int r = 0; r < h; ++r) {
        const bool across = r >= geo_.row && r < geo_.row + geo_.block;
        const int c0 = across ? 0 : geo_.col, c1 = across ? w : geo_.col + geo_.block;
        for (int j = 0; j < cols; ++j) {
          if (!f) f = &sums.local();
          const T* src = mi(i, j) + size_t(r) * stride_;
          int64_t* fr = f->data() + size_t(r) * w;
          for (int c = c0; c < c1; ++c) {
            int64_t sum = 0;
            for (int ch = 0; ch < Cc; ++ch) sum += src[size_t(c) * C + ch];
            fr[c] += sum;
          }
        }
      }
    });
    std::vector<int64_t> f(size_t(w) * h, 0);
    for (const std::vector<int64_t>& part : sums)
      for (size_t k = 0; k < f.size(); ++k) f[k] += part[k];
    gain_ = detail::flat_gains(f, w, h, geo_);
  }

  // The windows of role k (right, left, top, bottom neighbour) of MI row ni,
  // for the MIs marked needed, in working samples.
  void gather(Scratch& s, int k, int ni, int lo, int hi) const {
    const NeighbourSearch& n = searches_[k];
    const Window win = window(n, lo, hi);
    const int cols = g_.cols(), B = geo_.block, len = win.len;
    const size_t per_mi = size_t(B) * Cc * len;
    if (ni < 0 || ni >= g_.rows() || win.dhi < lo) return;
    std::vector<T>& lines = s.lines[k];
    lines.resize(per_mi * cols);
    const uint8_t* needed = &s.needed[size_t(k) * cols];
    for (int j = 0; j < cols; ++j)  // the unused tail of the last group
      if (needed[j])
        for (int f = 0; f < B * Cc; ++f)
          std::fill(&lines[j * per_mi + size_t(f) * len + win.inside],
                    &lines[j * per_mi + size_t(f + 1) * len], T(0));
    if (n.horizontal) {
      for (int f = 0; f < B; ++f) {
        const int r = geo_.row + f;
        const int64_t* gr = &gain_[size_t(r) * g_.mi_width() + win.first];
        for (int j = 0; j < cols; ++j) {
          if (!needed[j]) continue;
          const T* src = mi(ni, j) + size_t(r) * stride_ + size_t(win.first) * C;
          T* dst = &lines[j * per_mi + size_t(f) * Cc * len];
          for (int t = 0; t < win.inside; ++t)
            for (int ch = 0; ch < Cc; ++ch)
              dst[size_t(ch) * len + t] =
                  T(detail::working_sample(src[size_t(t) * C + ch], gr[t], kMaxv));
        }
      }
    } else {
      for (int t = 0; t < win.inside; ++t) {
        const int r = win.first + t;
        const int64_t* gr = &gain_[size_t(r) * g_.mi_width() + geo_.col];
        for (int j = 0; j < cols; ++j) {
          if (!needed[j]) continue;
          const T* src = mi(ni, j) + size_t(r) * stride_ + size_t(geo_.col) * C;
          T* dst = &lines[j * per_mi + t];
          for (int f = 0; f < B; ++f)
            for (int ch = 0; ch < Cc; ++ch)
              dst[(size_t(f) * Cc + ch) * len] =
                  T(detail::working_sample(src[size_t(f) * C + ch], gr[f], kMaxv));
        }
      }
    }
    std::vector<Q>& squares = s.squares[k];
    squares.resize(size_t(B) * len * cols);
    for (int j = 0; j < cols; ++j) {
      if (!needed[j]) continue;
      for (int f = 0; f < B; ++f) {
        Q* q = &squares[(size_t(j) * B + f) * len];
        const T* l = &lines[j * per_mi + size_t(f) * Cc * len];
        for (int t = 0; t < len; ++t) q[t] = Q(l[t]) * Q(l[t]);
        for (int ch = 1; ch < Cc; ++ch)
          for (int t = 0; t < len; ++t)
            q[t] += Q(l[size_t(ch) * len + t]) * Q(l[size_t(ch) * len + t]);
      }
    }
  }

  // Section 5: omega of MI (i, j), from its native reference block.
  double texture(int i, int j) const {
    const int B = geo_.block, N = B * B;
    const T* own = mi(i, j) + size_t(geo_.row) * stride_ + size_t(geo_.col) * C;
    __int128 va0 = 0;
    for (int ch = 0; ch < Cc; ++ch) {
      int64_t sum = 0, sq = 0;
      for (int u = 0; u < B; ++u)
        for (int v = 0; v < B; ++v) {
          const int64_t x = own[size_t(u) * stride_ + size_t(v) * C + ch];
          sum += x, sq += x * x;
        }
      va0 += __int128(N) * sq - __int128(sum) * sum;
    }
    return detail::texture_weight(va0, N, Cc, kMaxv);
  }

  // Section 5: the data term of MI (i, j) over lo..hi into out.
  void data_term(Scratch& s, int i, int j, double omega, int lo, int hi, double* out) const {
    const int B = geo_.block, N = B * B;
    const T* own = mi(i, j) + size_t(geo_.row) * stride_ + size_t(geo_.col) * C;
    detail::NeighbourCurves curves;
    if (omega > 0 || !skip_) {
      // Section 3's weights and the reference's weighted sums.
      s.w.resize(N);
      s.wa.resize(size_t(N) * Cc);
      auto A = [&](int u, int v, int ch) {
        return detail::working_sample(own[size_t(u) * stride_ + size_t(v) * C + ch],
                                      gain(geo_.row + u, geo_.col + v), kMaxv);
      };
      int64_t a0[Cc];
      for (int ch = 0; ch < Cc; ++ch) a0[ch] = A(B / 2, B / 2, ch);
      int64_t sw = 0, sa[Cc] = {}, saa[Cc] = {};
      for (int u = 0; u < B; ++u)
        for (int v = 0; v < B; ++v) {
          int64_t a[Cc], delta = 0;
          for (int ch = 0; ch < Cc; ++ch) a[ch] = A(u, v, ch), delta += std::abs(a[ch] - a0[ch]);
          const int wt = weight_table_.empty() ? detail::support_weight(delta, kMaxv)
                                               : weight_table_[size_t(delta)];
          const int k = u * B + v;
          s.w[k] = wt;
          sw += wt;
          for (int ch = 0; ch < Cc; ++ch) {
            s.wa[k * Cc + ch] = Acc(wt * a[ch]);
            sa[ch] += wt * a[ch], saa[ch] += wt * a[ch] * a[ch];
          }
        }
      Wide va = 0;
      for (int ch = 0; ch < Cc; ++ch) va += Wide(sw) * saa[ch] - Wide(sa[ch]) * sa[ch];
      for (int k = 0; k < 4; ++k) {
        const NeighbourSearch& n = searches_[k];
        const int ni = i + n.di, nj = j + n.dj;
        if (ni < 0 || ni >= g_.rows() || nj < 0 || nj >= g_.cols()) continue;
        std::vector<double>& curve = curves.curve[curves.count++];
        curve.assign(hi - lo + 1, std::numeric_limits<double>::infinity());
        const Window win = window(n, lo, hi);
        if (win.dhi < lo) continue;
        const T* lines = &s.lines[k][size_t(nj) * B * Cc * win.len];
        const Q* squares = &s.squares[k][size_t(nj) * B * win.len];
        match(s, n, win, lines, squares, lo, sw, sa, va, curve);
      }
    }
    detail::data_term(omega, curves, lo, hi, out);
  }

  // c_n(lo..dhi) from the window's lines into curve[d - lo].
  void match(Scratch& s, const NeighbourSearch& n, const Window& win, const T* lines,
             const Q* squares, int lo, int64_t sw, const int64_t* sa, Wide va,
             std::vector<double>& curve) const {
    s.ac.resize(size_t(win.groups) * kLanes);
    s.cc.resize(s.ac.size());
    s.c.resize(s.ac.size() * Cc);
    for (int gi = 0; gi < win.groups; ++gi)
      accumulate<T, Q, Cc, Acc>(lines, squares, win.len, s.w.data(), s.wa.data(), geo_.block,
                                n.horizontal, gi * kLanes, &s.ac[gi * kLanes],
                                &s.c[gi * kLanes * Cc], &s.cc[gi * kLanes]);
    for (int k = 0; k < win.nk; ++k) {
      const int gi = k / kLanes, t = k % kLanes;
      Wide cov = Wide(sw) * s.ac[k], vc = Wide(sw) * s.cc[k];
      for (int ch = 0; ch < Cc; ++ch) {
        const Wide c = s.c[(size_t(gi) * Cc + ch) * kLanes + t];
        cov -= Wide(sa[ch]) * c;
        vc -= c * c;
      }
      const int d = n.step > 0 ? lo + k : win.dhi - k;
      curve[d - lo] = detail::zncc_cost(double(cov), double(va), double(vc));
    }
  }

  bool skip_;  // DisparityParams::skip_textureless
  const LensletGrid& g_;
  DisparityGeometry geo_;
  const T* samples_;
  size_t stride_;
  std::array<NeighbourSearch, 4> searches_;
  std::vector<size_t> top_, left_;  // sample offsets of the MIs' rows and columns
  std::vector<int64_t> gain_;       // section 2, per MI pixel (cross only)
  std::vector<int> weight_table_;   // 8-bit: support_weight(delta) for delta 0..Cc*255
  mutable tbb::enumerable_thread_specific<Scratch> scratch_;
};

template <class T, int C, int Cc, class Acc, class Wide>
DisparityMap run(const LightField& lf, const DisparityGeometry& geo, const T* samples,
                 const DisparityParams& p, const EstimateHooks& hooks) {
  const RobustMatcher<T, C, Cc, Acc, Wide> m(lf, geo, samples, p.skip_textureless);
  return detail::estimate_robust(
      lf.grid.rows(), lf.grid.cols(), m.D(), p.search,
      [&](int i, int lo, int hi, const std::function<bool(int)>& want, double* terms,
          double* omega) { m.row_terms(i, lo, hi, want, terms, omega); },
      hooks);
}

}  // namespace

DisparityMap estimate_disparity_robust(const LightField& lf, const DisparityParams& resolved,
                                       const EstimateHooks& hooks) {
  if (!lf.grid.rectilinear())  // hexagonal or rotated (docs/hexagonal-and-rotated-grids.md)
    return general::estimate_disparity(lf, resolved, hooks, false);
  const DisparityGeometry geo = disparity_geometry(lf, resolved);
  return detail::with_samples(lf.image, [&](const auto* samples) {
    using T = std::remove_cv_t<std::remove_pointer_t<decltype(samples)>>;
    const double maxv = sizeof(T) == 2 ? 65535.0 : 255.0, N = double(geo.block) * geo.block,
                 Cc = geo.colour_channels;
    // Bounds of section 4's sums: each weighted sum <= 15 * N * Cc * maxv^2;
    // each product of two of them <= 225 * N^2 * Cc * maxv^2.
    const bool narrow = 15.0 * N * Cc * maxv * maxv < 2147483648.0;
    const bool wide = 225.0 * N * N * Cc * maxv * maxv >= 4.6e18;
    auto with_types = [&](auto acc, auto big) {
      using Acc = decltype(acc);
      using Wide = decltype(big);
      switch (lf.image.channels()) {
        case 1:
          return run<T, 1, 1, Acc, Wide>(lf, geo, samples, resolved, hooks);
        case 2:
          return run<T, 2, 1, Acc, Wide>(lf, geo, samples, resolved, hooks);
        case 3:
          return run<T, 3, 3, Acc, Wide>(lf, geo, samples, resolved, hooks);
        default:
          return run<T, 4, 3, Acc, Wide>(lf, geo, samples, resolved, hooks);
      }
    };
    // narrow implies !wide (N <= 2201 there).
    if (narrow) return with_types(int32_t{}, int64_t{});
    return wide ? with_types(int64_t{}, __int128{}) : with_types(int64_t{}, int64_t{});
  });
}

}  // namespace lf
