// Fast robust estimation (docs/robust-estimator.md): the function of
// reference/disparity_robust_ref.cpp with the same exact integer sums, but
//  - SAC of every candidate position at once: the neighbour's lines that the
//    blocks cover are copied to planar arrays along the search axis, and each
//    reference sample is multiplied into a contiguous run of positions (a
//    loop the compiler vectorises);
//  - SC and SCC come from prefix sums of the neighbour's column (horizontal)
//    or row (vertical) sums over the block's extent;
//  - textureless MIs (omega == 0) evaluate no candidate (section 3);
//  - micro images run in parallel (every MI's data term is independent).
#include <tbb/parallel_for.h>

#include <algorithm>
#include <cstdlib>
#include <limits>
#include <type_traits>

#include "lfview/render/disparity.hpp"
#include "render/disparity_robust_common.hpp"
#include "render/general_grid.hpp"
#include "render/sample_access.hpp"

namespace lf {
namespace {

// The accumulator of SAC: int32 when B*B*Cc*maxv^2 < 2^31 (8-bit samples and
// B <= 105, every block of a 74-pixel MI), which vectorises twice as wide.
bool narrow_enough(const DisparityGeometry& geo, int bits) {
  return bits == 8 &&
         int64_t(geo.block) * geo.block * geo.colour_channels * 255 * 255 < (int64_t(1) << 31);
}

// Lines hold 8-bit samples as int16 on the int32 path (SSE2 multiplies
// 16-bit lanes into 32-bit products), anything else as int64.
template <class Acc>
using Line = std::conditional_t<sizeof(Acc) == 4, int16_t, int64_t>;

// sac[pos] += A[u][v][ch] * line[f][ch][pos + shift] over the block, f and
// shift being (u, v) horizontally and (v, u) vertically. The hot loop of the
// estimator, compiled for AVX2 too and chosen at run time (GCC; clang 14, which
// builds the sanitizer and fuzz builds, has no target_clones on templates).
#if defined(__clang__)
#define LFVIEW_AVX2_CLONES
#else
#define LFVIEW_AVX2_CLONES __attribute__((target_clones("avx2", "default")))
#endif
template <class T, class Acc>
LFVIEW_AVX2_CLONES void accumulate_sac(const T* a, const Line<Acc>* line, Acc* sac, int B, int Cc,
                                       int extent, int positions, bool horizontal) {
  for (int u = 0; u < B; ++u)
    for (int v = 0; v < B; ++v)
      for (int ch = 0; ch < Cc; ++ch) {
        const Line<Acc> av = Line<Acc>(a[(size_t(u) * B + v) * Cc + ch]);
        const int f = horizontal ? u : v, shift = horizontal ? v : u;
        const Line<Acc>* l = &line[(size_t(f) * Cc + ch) * extent + shift];
        for (int pos = 0; pos < positions; ++pos) sac[pos] += Acc(av) * Acc(l[pos]);
      }
}

template <class T, int C, int Cc, class Acc>
class RobustMatcher {
 public:
  RobustMatcher(const LightField& lf, const DisparityGeometry& geo, const T* samples)
      : g_(lf.grid), geo_(geo), samples_(samples), stride_(size_t(lf.image.width()) * C) {
    maxv_ = sizeof(T) == 2 ? 65535 : 255;
    D_ = std::max(geo.max_dh, geo.max_dv);
  }
  int D() const { return D_; }

  // omega of MI (i, j) and its data term C(p, 0..D) into out.
  double data_term(int i, int j, double* out) const {
    const int B = geo_.block;
    const int64_t N = int64_t(B) * B;
    std::vector<T> a(size_t(B) * B * Cc);  // A[u][v][ch]
    int64_t sa[Cc] = {}, saa[Cc] = {};
    const T* src = mi(i, j) + size_t(geo_.row) * stride_ + size_t(geo_.col) * C;
    for (int u = 0; u < B; ++u)
      for (int v = 0; v < B; ++v)
        for (int ch = 0; ch < Cc; ++ch) {
          const T x = src[u * stride_ + v * C + ch];
          a[(size_t(u) * B + v) * Cc + ch] = x;
          sa[ch] += x, saa[ch] += int64_t(x) * x;
        }
    __int128 va = 0;
    for (int ch = 0; ch < Cc; ++ch) va += __int128(N) * saa[ch] - __int128(sa[ch]) * sa[ch];
    const double omega = detail::texture_weight(va, N, Cc, maxv_);
    detail::NeighbourCurves curves;
    const int di[4] = {0, 0, -1, 1}, dj[4] = {1, -1, 0, 0};
    for (int k = 0; k < 4 && omega > 0; ++k) {
      const int ni = i + di[k], nj = j + dj[k];
      if (ni < 0 || ni >= g_.rows() || nj < 0 || nj >= g_.cols()) continue;
      match(a.data(), sa, va, mi(ni, nj), di[k] == 0, curves.curve[curves.count++]);
    }
    detail::data_term(omega, curves, D_, out);
    return omega;
  }

 private:
  const T* mi(int i, int j) const {
    return samples_ + size_t(g_.mi_top(i)) * stride_ + size_t(g_.mi_left(j)) * C;
  }

  // c_n(0..D) against the neighbour whose MI starts at nb.
  void match(const T* a, const int64_t* sa, __int128 va, const T* nb, bool horizontal,
             std::vector<double>& curve) const {
    const int B = geo_.block;
    const int64_t N = int64_t(B) * B;
    const int ref = horizontal ? geo_.col : geo_.row;
    const int extent = horizontal ? g_.mi_width() : g_.mi_height(), last = extent - B;
    const int limit = horizontal ? geo_.max_dh : geo_.max_dv;
    // Prefix sums along the search axis of the line sums across the block.
    std::vector<int64_t> ps(size_t(extent + 1) * Cc, 0), pss(size_t(extent + 1) * Cc, 0);
    for (int x = 0; x < extent; ++x)
      for (int ch = 0; ch < Cc; ++ch) {
        int64_t s = 0, ss = 0;
        for (int t = 0; t < B; ++t) {
          const int64_t v = horizontal ? nb[size_t(geo_.row + t) * stride_ + size_t(x) * C + ch]
                                       : nb[size_t(x) * stride_ + size_t(geo_.col + t) * C + ch];
          s += v, ss += v * v;
        }
        ps[size_t(x + 1) * Cc + ch] = ps[size_t(x) * Cc + ch] + s;
        pss[size_t(x + 1) * Cc + ch] = pss[size_t(x) * Cc + ch] + ss;
      }
    // line[f][ch][x]: the neighbour's line f across the block (row row+f
    // when horizontal, column col+f when vertical) along the search axis.
    const int positions = last + 1;
    std::vector<Line<Acc>> line(size_t(B) * Cc * extent);
    std::vector<Acc> sac(positions, 0);
    for (int f = 0; f < B; ++f)
      for (int x = 0; x < extent; ++x)
        for (int ch = 0; ch < Cc; ++ch)
          line[(size_t(f) * Cc + ch) * extent + x] =
              horizontal ? nb[size_t(geo_.row + f) * stride_ + size_t(x) * C + ch]
                         : nb[size_t(x) * stride_ + size_t(geo_.col + f) * C + ch];
    accumulate_sac<T, Acc>(a, line.data(), sac.data(), B, Cc, extent, positions, horizontal);
    curve.assign(D_ + 1, std::numeric_limits<double>::infinity());
    for (int pos = 0; pos <= last; ++pos) {
      const int d = std::abs(ref - pos);
      if (d > limit) continue;
      __int128 cov = __int128(N) * int64_t(sac[pos]), vc = 0;
      for (int ch = 0; ch < Cc; ++ch) {
        const int64_t sc = ps[size_t(pos + B) * Cc + ch] - ps[size_t(pos) * Cc + ch];
        const int64_t scc = pss[size_t(pos + B) * Cc + ch] - pss[size_t(pos) * Cc + ch];
        cov -= __int128(sa[ch]) * sc;
        vc += __int128(N) * scc - __int128(sc) * sc;
      }
      curve[d] = std::min(curve[d], detail::zncc_cost(cov, va, vc));
    }
  }

  const LensletGrid& g_;
  DisparityGeometry geo_;
  const T* samples_;
  size_t stride_;
  int64_t maxv_ = 255;
  int D_ = 0;
};

template <class T, int C, int Cc, class Acc>
DisparityMap run(const LightField& lf, const DisparityGeometry& geo, const T* samples,
                 const EstimateHooks& hooks) {
  const RobustMatcher<T, C, Cc, Acc> m(lf, geo, samples);
  const int rows = lf.grid.rows(), cols = lf.grid.cols(), n = m.D() + 1;
  std::vector<double> data(size_t(rows) * cols * n), omega(size_t(rows) * cols);
  std::atomic<int> done{0};
  auto cancelled = [&] { return hooks.cancel && hooks.cancel->load(std::memory_order_relaxed); };
  tbb::parallel_for(tbb::blocked_range<int>(0, rows, 1), [&](const tbb::blocked_range<int>& r) {
    for (int i = r.begin(); i != r.end(); ++i) {
      if (cancelled()) return;
      for (int j = 0; j < cols; ++j) {
        const size_t q = size_t(i) * cols + j;
        omega[q] = m.data_term(i, j, &data[q * n]);
      }
      if (hooks.progress) hooks.progress(double(++done) / rows);
    }
  });
  if (cancelled()) throw EstimationCancelled();
  return detail::aggregate_robust(rows, cols, m.D(), data, omega);
}

}  // namespace

DisparityMap estimate_disparity_robust(const LightField& lf, const DisparityParams& resolved,
                                       const EstimateHooks& hooks) {
  if (!lf.grid.rectilinear())  // hexagonal or rotated (docs/hexagonal-and-rotated-grids.md)
    return general::estimate_disparity(lf, resolved, hooks, false);
  const DisparityGeometry geo = disparity_geometry(lf, resolved);
  return detail::with_samples(lf.image, [&](const auto* samples) {
    using T = std::remove_cv_t<std::remove_pointer_t<decltype(samples)>>;
    auto with_acc = [&](auto acc) {
      using Acc = decltype(acc);
      switch (lf.image.channels()) {
        case 1:
          return run<T, 1, 1, Acc>(lf, geo, samples, hooks);
        case 2:
          return run<T, 2, 1, Acc>(lf, geo, samples, hooks);
        case 3:
          return run<T, 3, 3, Acc>(lf, geo, samples, hooks);
        default:
          return run<T, 4, 3, Acc>(lf, geo, samples, hooks);
      }
    };
    return narrow_enough(geo, lf.image.bits()) ? with_acc(int32_t{}) : with_acc(int64_t{});
  });
}

}  // namespace lf
