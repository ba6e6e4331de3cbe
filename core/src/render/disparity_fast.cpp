// Fast disparity estimation: the function of src/reference/disparity_ref.cpp,
// computed with the same exact comparison, but
//  - candidates are visited from the most likely disparity outwards, and a
//    candidate's sum stops as soon as it provably loses to the best so far
//    (a conservative SSD limit; the final decision stays exact);
//  - a candidate whose alpha term alone already loses is never summed;
//  - micro images run in parallel: all at once with alpha = 0, and along
//    anti-diagonal wavefronts with alpha > 0, where MI (i, j) needs the final
//    K of (i, j-1) and (i-1, j), both on the previous diagonal.
// Visiting order never changes the result: better() is a total order.
#include <hwy/highway.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <cstdlib>
#include <limits>
#include <type_traits>

#include "lfview/render/disparity.hpp"
#include "render/disparity_cost.hpp"
#include "render/general_grid.hpp"
#include "render/row_ssd-inl.hpp"
#include "render/sample_access.hpp"

namespace lf {
namespace {

using detail::Candidate;
using detail::CostContext;

template <class T, int C, int Cc>
class Estimator {
 public:
  Estimator(const LightField& lf, const DisparityParams& p, const T* samples)
      : g_(lf.grid),
        geo_(disparity_geometry(lf, p)),
        alpha_(p.alpha),
        samples_(samples),
        stride_(size_t(lf.image.width()) * C) {
    const int64_t maxv = sizeof(T) == 2 ? 65535 : 255;
    D_ = int64_t(geo_.block) * geo_.block * Cc * maxv * maxv;
  }

  // K of MI (i, j), given the final K of its left and top neighbours (-1
  // when absent or not needed) and a guess of its disparity.
  int estimate(int i, int j, int k_left, int k_top, int guess) const {
    const CostContext ctx = detail::make_cost_context(D_, alpha_, geo_.maxd, k_left, k_top);
    if (ctx.regularised) guess = ctx.twice_n / 2;
    const T* a = mi(i, j) + size_t(geo_.row) * stride_ + size_t(geo_.col) * C;
    int sum = 0, count = 0;
    const int di[4] = {0, 0, -1, 1}, dj[4] = {1, -1, 0, 0};
    for (int n = 0; n < 4; ++n) {
      const int ni = i + di[n], nj = j + dj[n];
      if (ni < 0 || ni >= g_.rows() || nj < 0 || nj >= g_.cols()) continue;
      const int d = search(ctx, a, mi(ni, nj), di[n] == 0, guess);
      guess = d;  // the neighbours of one MI mostly agree
      sum += d;
      ++count;
    }
    return (2 * sum + count) / (2 * count);  // round half up (eq. 15)
  }

 private:
  const T* mi(int i, int j) const {
    return samples_ + size_t(g_.mi_top(i)) * stride_ + size_t(g_.mi_left(j)) * C;
  }

  // SSD of the reference block against the block at b, or any value above
  // `limit` as soon as the partial sum exceeds it.
  int64_t block_ssd(const T* a, const T* b, int64_t limit) const {
    int64_t s = 0;
    detail::prefetch_block(b, stride_, geo_.block, geo_.block * C);
    for (int u = 0; u < geo_.block; ++u, a += stride_, b += stride_) {
      s += HWY_NAMESPACE::row_ssd<T, C, Cc>(a, b, geo_.block);
      if (s > limit) break;
    }
    return s;
  }

  // The best disparity against one neighbour, whose MI starts at nb.
  int search(const CostContext& ctx, const T* a, const T* nb, bool horizontal, int guess) const {
    const int ref = horizontal ? geo_.col : geo_.row;
    const int last = (horizontal ? g_.mi_width() : g_.mi_height()) - geo_.block;
    const int dmax = horizontal ? geo_.max_dh : geo_.max_dv;
    bool have = false;
    Candidate best;
    auto visit = [&](int d, int pos) {
      const T* b = horizontal ? nb + size_t(geo_.row) * stride_ + size_t(pos) * C
                              : nb + size_t(pos) * stride_ + size_t(geo_.col) * C;
      const int64_t limit =
          have ? detail::ssd_limit(ctx, best, d) : std::numeric_limits<int64_t>::max();
      if (limit < 0) return;  // its alpha term alone loses
      const int64_t s = block_ssd(a, b, limit);
      if (s > limit) return;
      const Candidate c{s, d};
      if (!have || detail::better(ctx, c, best)) best = c;
      have = true;
    };
    auto visit_d = [&](int d) {
      if (ref - d >= 0) visit(d, ref - d);
      if (d > 0 && ref + d <= last) visit(d, ref + d);
    };
    const int g = std::clamp(guess, 0, dmax);
    visit_d(g);
    for (int step = 1; g - step >= 0 || g + step <= dmax; ++step) {
      if (g + step <= dmax) visit_d(g + step);
      if (g - step >= 0) visit_d(g - step);
    }
    return best.d;
  }

  const LensletGrid& g_;
  DisparityGeometry geo_;
  double alpha_;
  const T* samples_;
  size_t stride_;
  int64_t D_ = 1;
};

// Progress and cancellation between rows or wavefronts (EstimateHooks).
class Monitor {
 public:
  Monitor(const EstimateHooks& h, int total) : hooks_(h), total_(total) {}
  bool cancelled() const { return hooks_.cancel && hooks_.cancel->load(std::memory_order_relaxed); }
  void step() {
    const int d = ++done_;
    if (hooks_.progress) hooks_.progress(double(d) / total_);
  }
  void finish() const {
    if (cancelled()) throw EstimationCancelled();
  }

 private:
  const EstimateHooks& hooks_;
  int total_;
  std::atomic<int> done_{0};
};

template <class T, int C, int Cc>
DisparityMap run(const LightField& lf, const DisparityParams& p, const T* samples,
                 const EstimateHooks& hooks) {
  const Estimator<T, C, Cc> est(lf, p, samples);
  const int rows = lf.grid.rows(), cols = lf.grid.cols();
  DisparityMap K(rows, cols);
  const DisparityGeometry geo = disparity_geometry(lf, p);
  if (p.alpha == 0 || geo.maxd == 0) {
    // Every MI is independent; a row runs left to right so each MI can start
    // its search at its left neighbour's K.
    Monitor monitor(hooks, rows);
    tbb::parallel_for(tbb::blocked_range<int>(0, rows, 1), [&](const tbb::blocked_range<int>& r) {
      for (int i = r.begin(); i != r.end(); ++i) {
        if (monitor.cancelled()) return;
        int guess = 0;
        for (int j = 0; j < cols; ++j) guess = K.at(i, j) = est.estimate(i, j, -1, -1, guess);
        monitor.step();
      }
    });
    monitor.finish();
    return K;
  }
  Monitor monitor(hooks, rows + cols - 1);
  for (int t = 0; t <= rows + cols - 2; ++t) {
    if (monitor.cancelled()) break;
    const int lo = std::max(0, t - cols + 1), hi = std::min(rows - 1, t);
    tbb::parallel_for(
        tbb::blocked_range<int>(lo, hi + 1, 1), [&](const tbb::blocked_range<int>& r) {
          for (int i = r.begin(); i != r.end(); ++i) {
            const int j = t - i;
            const int left = j > 0 ? K.at(i, j - 1) : -1, top = i > 0 ? K.at(i - 1, j) : -1;
            K.at(i, j) = est.estimate(i, j, left, top, left >= 0 ? left : std::max(top, 0));
          }
        });
    monitor.step();
  }
  monitor.finish();
  return K;
}

}  // namespace

DisparityMap estimate_disparity(const LightField& lf, const DisparityParams& params,
                                const EstimateHooks& hooks) {
  if (!lf.grid.rectilinear())  // hexagonal or rotated (docs/hexagonal-and-rotated-grids.md)
    return general::estimate_disparity(lf, params, hooks, false);
  const DisparityParams p = resolve(lf.grid, params);
  if (p.method == DisparityMethod::Robust) return estimate_disparity_robust(lf, p, hooks);
  return detail::with_samples(lf.image, [&](const auto* samples) {
    using T = std::remove_cv_t<std::remove_pointer_t<decltype(samples)>>;
    switch (lf.image.channels()) {
      case 1:
        return run<T, 1, 1>(lf, p, samples, hooks);
      case 2:
        return run<T, 2, 1>(lf, p, samples, hooks);
      case 3:
        return run<T, 3, 3>(lf, p, samples, hooks);
      default:
        return run<T, 4, 3>(lf, p, samples, hooks);
    }
  });
}

}  // namespace lf
