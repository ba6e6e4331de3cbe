// Fast hexagonal disparity estimation (docs/hexagonal-and-rotated-grids.md
// section 6): the reference's candidates and exact comparison, as the
// rectangular fast path (disparity_fast.cpp) computes the spec's:
//  - candidates are visited from the most likely disparity outwards (the
//    regularised mean, else the previous neighbour's K), so the best is found
//    early and every other candidate's SSD stops as soon as it loses; with
//    alpha each side stops once the alpha term alone loses;
//  - whole-pixel candidates (every in-row one, and t = 0) sum plain integer
//    differences, scaled by 256^2 afterwards; fractional ones interpolate,
//    8-bit rows in 16-bit lanes (one dot product where the weights share a
//    factor of 8, FactoredRows: a regular array's diagonals; else three,
//    row_ssd_split), padded to whole vectors;
//  - the channel count is a template parameter;
//  - micro images run in parallel (wavefronts of constant 2i + j when
//    alpha > 0, so that raster order holds);
//  - compiled once per SIMD target and dispatched at run time (the sums are
//    exact integers, so every target gives the same map).
// Visiting order never changes the result: better() is a total order and
// every stop is a conservative SSD limit.
// The order is required: the targets, then foreach_target (which re-includes
// this file once per target), then highway.
// clang-format off
#undef HWY_TARGET_INCLUDE
#define HWY_TARGET_INCLUDE "render/hex/hex_disparity.cpp"
#include "render/simd_targets.hpp"
#include <hwy/foreach_target.h>
#include <hwy/highway.h>
// clang-format on

#include <tbb/parallel_for.h>

#include <algorithm>
#include <atomic>
#include <cstdlib>
#include <limits>
#include <numeric>
#include <type_traits>
#include <vector>

#include "lfview/util/error.hpp"
#include "render/disparity_cost.hpp"
#include "render/hex/hex_render.hpp"
#include "render/row_ssd-inl.hpp"
#include "render/sample_access.hpp"

HWY_BEFORE_NAMESPACE();
namespace lf::hex {
namespace HWY_NAMESPACE {
namespace {

namespace hn = hwy::HWY_NAMESPACE;

// Exact SSD of one block row against the candidate read bilinearly in
// sixteenths (weights w00..w11, next row b1, next column `next` samples on),
// in 1/256 steps.
template <class T, int C, int Cc>
inline int64_t row_ssd_bilinear(const T* a, const T* b, const T* b1, int next, int B, int w00,
                                int w01, int w10, int w11) {
  if constexpr (sizeof(T) == 1) {
    // |256 a - interpolated| <= 65280, so each square fits 32 unsigned bits.
    uint64_t acc = 0;
    if constexpr (C == Cc) {  // one contiguous run of B * C samples
      for (int k = 0; k < B * C; ++k) {
        const int32_t interpolated =
            w00 * b[k] + w01 * b[k + next] + w10 * b1[k] + w11 * b1[k + next];
        const uint32_t d = uint32_t(int32_t(a[k]) * kBilinearScale - interpolated);
        acc += uint64_t(d * d);
      }
      return int64_t(acc);
    }
    for (int v = 0; v < B; ++v)
      for (int ch = 0; ch < Cc; ++ch) {
        const int k = v * C + ch;
        const int32_t interpolated =
            w00 * b[k] + w01 * b[k + next] + w10 * b1[k] + w11 * b1[k + next];
        const uint32_t d = uint32_t(int32_t(a[k]) * kBilinearScale - interpolated);
        acc += uint64_t(d * d);
      }
    return int64_t(acc);
  } else {
    int64_t acc = 0;
    for (int v = 0; v < B; ++v)
      for (int ch = 0; ch < Cc; ++ch) {
        const int k = v * C + ch;
        const int64_t interpolated = int64_t(w00) * b[k] + int64_t(w01) * b[k + next] +
                                     int64_t(w10) * b1[k] + int64_t(w11) * b1[k + next];
        const int64_t d = int64_t(a[k]) * kBilinearScale - interpolated;
        acc += d * d;
      }
    return acc;
  }
}

// The same for 8-bit samples in one contiguous run of n <= 128 samples, in
// 16-bit lanes: with H0 = (16 - qx) b + qx b' (the row, and b' its next
// column) and H1 likewise on the next row, both <= 4080, the difference is
// 256 a - ((16 - qy) H0 + qy H1) = 16 e + qy f with e = 16 a - H0 and
// f = H0 - H1, so its square sums to 256 See + 32 qy Sef + qy^2 Sff: three
// 16-bit dot products (each term <= 4080^2, n of them < 2^31), exact.
inline int64_t row_ssd_split(const uint8_t* a, const uint8_t* b, const uint8_t* b1, int next, int n,
                             int qx, int qy) {
  const int16_t wl = int16_t(16 - qx), wr = int16_t(qx);
  int32_t see = 0, sef = 0, sff = 0;
  for (int k = 0; k < n; ++k) {
    const int16_t h0 = int16_t(wl * b[k] + wr * b[k + next]);
    const int16_t h1 = int16_t(wl * b1[k] + wr * b1[k + next]);
    const int16_t e = int16_t(16 * a[k] - h0), f = int16_t(h0 - h1);
    see += e * e;
    sef += e * f;
    sff += f * f;
  }
  return 256 * int64_t(see) + 32 * int64_t(qy) * sef + int64_t(qy) * qy * sff;
}
constexpr int kSplitSamples = 128;

// The same two sums over n rounded up to whole vectors (kPad samples), the
// samples past n (read, never counted) masked out by mask[k] = k < n ? ~0 : 0:
// no scalar remainder, the vector body only.
constexpr int kPad = 32;
inline int64_t row_ssd_split_masked(const uint8_t* a, const uint8_t* b, const uint8_t* b1, int next,
                                    int padded, int qx, int qy, const int16_t* mask) {
  const int16_t wl = int16_t(16 - qx), wr = int16_t(qx);
  int32_t see = 0, sef = 0, sff = 0;
  for (int k = 0; k < padded; ++k) {
    const int16_t h0 = int16_t(wl * b[k] + wr * b[k + next]);
    const int16_t h1 = int16_t(wl * b1[k] + wr * b1[k + next]);
    const int16_t e = int16_t((16 * a[k] - h0) & mask[k]), f = int16_t((h0 - h1) & mask[k]);
    see += e * e;
    sef += e * f;
    sff += f * f;
  }
  return 256 * int64_t(see) + 32 * int64_t(qy) * sef + int64_t(qy) * qy * sff;
}

// The same when the five weights (256 for the reference, w00..w11 for the
// candidate) share a factor d >= 8, as every fraction of a regular hexagonal
// array's diagonals does (qx 0 or 8): the difference divided by d,
// g = (256 a - w00 b - w01 b' - w10 b1 - w11 b1') / d, lies in -8160..8160
// (16-bit lanes, each product too), so g^2 in pairs summed in 32-bit lanes
// stays exact for 16 vectors (at most 32 squares a lane, < 2^31), and the
// rows' sum is d^2 times theirs: one dot product instead of three. Rows are
// added to the lanes (added up in 64 bits every 16 vectors, and whenever
// sum() is asked for, every other row). `w` holds the five weights divided
// by d; `b_next` says whether w01, w11 are non-zero (qx > 0).
template <bool b_next>
class FactoredRows {
 public:
  explicit FactoredRows(const int16_t* w)
      : wa_(hn::Set(d16_, w[0])),
        w00_(hn::Set(d16_, w[1])),
        w01_(hn::Set(d16_, w[2])),
        w10_(hn::Set(d16_, w[3])),
        w11_(hn::Set(d16_, w[4])) {}

  HWY_INLINE void add(const uint8_t* a, const uint8_t* b, const uint8_t* b1, int next, int padded,
                      const int16_t* mask) {
    const int N = int(hn::Lanes(d16_));
    for (int k = 0; k < padded; k += N) {
      auto g = hn::Sub(hn::Mul(wa_, load(a + k)), hn::Mul(w00_, load(b + k)));
      g = hn::Sub(g, hn::Mul(w10_, load(b1 + k)));
      if constexpr (b_next) {
        g = hn::Sub(g, hn::Mul(w01_, load(b + k + next)));
        g = hn::Sub(g, hn::Mul(w11_, load(b1 + k + next)));
      }
      g = hn::And(g, hn::LoadU(d16_, mask + k));
      acc_ = hn::ReorderWidenMulAccumulate(d32_, g, g, acc_, acc1_);
      if (++vectors_ == 16) flush();
    }
  }
  // The sum of every row added so far.
  HWY_INLINE int64_t sum() {
    flush();
    return total_;
  }

 private:
  using D16 = hn::ScalableTag<int16_t>;
  using D32 = hn::RepartitionToWide<D16>;
  using V32 = hn::Vec<D32>;
  HWY_INLINE hn::Vec<D16> load(const uint8_t* p) const {
    return hn::BitCast(
        d16_, hn::PromoteTo(hn::RebindToUnsigned<D16>(), hn::LoadU(hn::Rebind<uint8_t, D16>(), p)));
  }
  HWY_INLINE void flush() {
    HWY_ALIGN int32_t lanes[2 * hn::MaxLanes(D32())];
    hn::Store(acc_, d32_, lanes);
    hn::Store(acc1_, d32_, lanes + hn::Lanes(d32_));
    for (size_t q = 0; q < 2 * hn::Lanes(d32_); ++q) total_ += lanes[q];
    acc_ = acc1_ = hn::Zero(d32_);
    vectors_ = 0;
  }
  D16 d16_;
  D32 d32_;
  hn::Vec<D16> wa_, w00_, w01_, w10_, w11_;
  V32 acc_ = hn::Zero(D32()), acc1_ = hn::Zero(D32());
  int vectors_ = 0;
  int64_t total_ = 0;
};

inline int32_t row_ssd_whole_masked(const uint8_t* a, const uint8_t* b, int padded,
                                    const int16_t* mask) {
  int32_t acc = 0;
  for (int k = 0; k < padded; ++k) {
    const int16_t d = int16_t((int16_t(a[k]) - int16_t(b[k])) & mask[k]);
    acc += d * d;
  }
  return acc;
}

// One neighbour direction's candidates, the same for every MI: those whose
// block (and the extra row or column a fraction reads) lies inside the MI,
// as (position, t) for t = +-d at index 2d and 2d + 1 (d = |t|), and the
// largest d that fits.
struct Direction {
  std::vector<CandidatePosition> at;  // index 2|t| + (t < 0)
  std::vector<char> fits;
  int dmax = 0;
};

template <class T, int C, int Cc>
class Estimator {
 public:
  Estimator(const LightField& s, const Stagger& st, const DisparityParams& p, const T* samples,
            int64_t D)
      : s_(s),
        st_(st),
        geo_(disparity_geometry(s, p)),
        alpha_(p.alpha),
        D_(D),
        samples_(samples),
        stride_(size_t(s.image.width()) * C),
        limit_(p.max_disparity < 0 ? std::numeric_limits<int>::max() : p.max_disparity) {
    const LensletGrid& g = s.grid;
    end_ = samples + size_t(s.image.height()) * stride_;
    const int n = geo_.block * C;
    padded_ = (n + kPad - 1) / kPad * kPad;
    mask_.assign(size_t(padded_), 0);
    for (int k = 0; k < n; ++k) mask_[k] = -1;
    reach_ = std::max(g.mi_width(), g.mi_height()) * 2 + 2;
    // The six baselines of section 6, the same (dx, dy) for every MI.
    const double dirs[6][2] = {{-1, 0},        {1, 0},         {-0.5, -st.rho},
                               {0.5, -st.rho}, {-0.5, st.rho}, {0.5, st.rho}};
    const int B = geo_.block, h = g.mi_height(), w = g.mi_width();
    const int dlimit = std::min(reach_, limit_);
    for (int n = 0; n < 6; ++n) {
      Neighbour nb;
      nb.dx = dirs[n][0];
      nb.dy = dirs[n][1];
      Direction& dir = dirs_[n];
      dir.at.resize(size_t(2 * dlimit + 2));
      dir.fits.assign(dir.at.size(), 0);
      for (int d = 0; d <= dlimit; ++d)
        for (int side = 0; side < 2; ++side) {
          const CandidatePosition cp = candidate_position(nb, side ? -d : d);
          const int r0 = geo_.row + cp.dr, c0 = geo_.col + cp.dc;
          const size_t k = size_t(2 * d + side);
          dir.at[k] = cp;
          dir.fits[k] = (d > 0 || side == 0) && r0 >= 0 && c0 >= 0 && r0 + B + (cp.qy > 0) <= h &&
                        c0 + B + (cp.qx > 0) <= w;
          if (dir.fits[k]) dir.dmax = std::max(dir.dmax, d);
        }
    }
  }

  // K of MI (i, j) given the final K map of the MIs before it (raster order).
  int estimate(int i, int j, const DisparityMap& K) const {
    Neighbour nb[6];
    const int count = hex_neighbours(s_.grid, st_, i, j, nb);
    int earlier[3], e = 0;
    for (int n = 0; n < count; ++n)
      if (nb[n].i < i || (nb[n].i == i && nb[n].j < j)) earlier[e++] = K.at(nb[n].i, nb[n].j);
    const detail::CostContext ctx =
        detail::make_cost_context_mean(D_, alpha_, geo_.maxd, earlier, e);
    int guess = ctx.regularised ? (ctx.twice_n + ctx.den / 2) / ctx.den : (e ? earlier[0] : 0);
    const T* a = mi(i, j) + size_t(geo_.row) * stride_ + size_t(geo_.col) * C;
    int sum = 0;
    for (int n = 0; n < count; ++n) {
      const int d = search(ctx, a, mi(nb[n].i, nb[n].j), dirs_[direction(nb[n])], guess);
      if (!ctx.regularised) guess = d;  // the neighbours of one MI mostly agree
      sum += d;
    }
    return (2 * sum + count) / (2 * count);  // round half up of the mean
  }

 private:
  const T* mi(int i, int j) const {
    const LensletGrid& g = s_.grid;
    return samples_ + size_t(i * g.mi_height()) * stride_ + size_t(j * g.mi_width()) * C;
  }

  static int direction(const Neighbour& n) {
    if (n.dy == 0) return n.dx < 0 ? 0 : 1;
    return (n.dy < 0 ? 2 : 4) + (n.dx < 0 ? 0 : 1);
  }

  // Whether the padded reads of both blocks (their last rows, the candidate's
  // extra row `down` and column `next` included) stay inside the image.
  bool fits_padded(const T* a, const T* b, size_t down, int next) const {
    const size_t last = size_t(geo_.block - 1) * stride_ + size_t(padded_);
    return a + last <= end_ && b + last + down + size_t(next) <= end_;
  }

  // SSD in 1/256 steps of the reference block against the candidate at
  // cp's position in the neighbour's MI `b` (its block's top-left); any value
  // above `limit` once the partial sum passes it.
  int64_t block_ssd(const T* a, const T* b, const CandidatePosition& cp, int64_t limit) const {
    const int B = geo_.block;
    int64_t sum = 0;
    // The candidate's rows lie a whole image row apart: ask for them all at once.
    detail::prefetch_block(b, stride_, B + (cp.qy > 0), (B + (cp.qx > 0)) * C);
    if (cp.qx == 0 && cp.qy == 0) {
      constexpr int64_t scale = int64_t(kBilinearScale) * kBilinearScale;
      const int64_t whole_limit = limit / scale;  // sum * scale > limit <=> sum > limit / scale
      if constexpr (sizeof(T) == 1 && C == Cc) {
        if (B * C <= kSplitSamples && fits_padded(a, b, 0, 0)) {
          for (int u = 0; u < B; ++u, a += stride_, b += stride_) {
            sum += row_ssd_whole_masked(a, b, padded_, mask_.data());
            if (sum > whole_limit) break;
          }
          return sum * scale;
        }
      }
      for (int u = 0; u < B; ++u, a += stride_, b += stride_) {
        sum += lf::HWY_NAMESPACE::row_ssd<T, C, Cc>(a, b, B);  // whole-pixel, unscaled
        if (sum > whole_limit) break;
      }
      return sum * scale;
    }
    const int w00 = (16 - cp.qx) * (16 - cp.qy), w01 = cp.qx * (16 - cp.qy),
              w10 = (16 - cp.qx) * cp.qy, w11 = cp.qx * cp.qy;
    const int next = cp.qx ? C : 0;
    const size_t down = cp.qy ? stride_ : 0;
    if constexpr (sizeof(T) == 1 && C == Cc) {
      const int d = std::gcd(std::gcd(std::gcd(256, w00), std::gcd(w01, w10)), w11);
      if (d >= 8 && B * C <= kSplitSamples && fits_padded(a, b, down, next)) {
        const int16_t wd[5] = {int16_t(256 / d), int16_t(w00 / d), int16_t(w01 / d),
                               int16_t(w10 / d), int16_t(w11 / d)};
        const int64_t scale = int64_t(d) * d;
        const int64_t factored_limit =
            limit / scale;  // sum * scale > limit <=> sum > limit / scale
        // The limit is checked every other row: a sum that stops one row
        // later is still above it, and the lanes are added up half as often.
        auto rows_sum = [&](auto rows) {
          for (int u = 0; u < B; ++u, a += stride_, b += stride_) {
            rows.add(a, b, b + down, next, padded_, mask_.data());
            if ((u & 1) && rows.sum() > factored_limit) break;
          }
          return rows.sum() * scale;
        };
        return next ? rows_sum(FactoredRows<true>(wd)) : rows_sum(FactoredRows<false>(wd));
      }
      if (B * C <= kSplitSamples && fits_padded(a, b, down, next)) {
        for (int u = 0; u < B; ++u, a += stride_, b += stride_) {
          sum += row_ssd_split_masked(a, b, b + down, next, padded_, cp.qx, cp.qy, mask_.data());
          if (sum > limit) break;
        }
        return sum;
      }
      if (B * C <= kSplitSamples) {
        for (int u = 0; u < B; ++u, a += stride_, b += stride_) {
          sum += row_ssd_split(a, b, b + down, next, B * C, cp.qx, cp.qy);
          if (sum > limit) break;
        }
        return sum;
      }
    }
    for (int u = 0; u < B; ++u, a += stride_, b += stride_) {
      sum += row_ssd_bilinear<T, C, Cc>(a, b, b + down, next, B, w00, w01, w10, w11);
      if (sum > limit) break;
    }
    return sum;
  }

  // The best disparity against one neighbour (whose MI starts at `nb`).
  int search(const detail::CostContext& ctx, const T* a, const T* nb, const Direction& dir,
             int guess) const {
    bool have = false;
    detail::Candidate best;
    // Without the alpha term the limit is the best SSD and the order plain
    // (ssd, d): ssd_limit() and better() reduce to that, inline here.
    auto cap_of = [&](int d) {
      if (!have) return std::numeric_limits<int64_t>::max();
      return ctx.regularised ? detail::ssd_limit(ctx, best, d) : best.ssd;
    };
    auto wins = [&](const detail::Candidate& c) {
      if (!ctx.regularised) return c.ssd < best.ssd || (c.ssd == best.ssd && c.d < best.d);
      return detail::better(ctx, c, best);
    };
    // Both candidates of disparity d (t = +-d) against one SSD limit, renewed
    // only when the first changed the best; false when the alpha term alone
    // loses (the limit is negative).
    auto visit_d = [&](int d) {
      const size_t k0 = size_t(2 * d);
      if (!dir.fits[k0] && !dir.fits[k0 + 1]) return true;
      int64_t cap = cap_of(d);
      if (cap < 0) return false;  // even a perfect match loses
      for (size_t k = k0; k <= k0 + 1; ++k) {
        if (!dir.fits[k]) continue;
        const CandidatePosition& cp = dir.at[k];
        const T* b = nb + size_t(geo_.row + cp.dr) * stride_ + size_t(geo_.col + cp.dc) * C;
        const int64_t ssd = block_ssd(a, b, cp, cap);
        if (have && ssd > cap) continue;
        const detail::Candidate c{ssd, d};
        if (!have || wins(c)) {
          best = c;
          have = true;
          cap = cap_of(d);
          if (cap < 0) break;
        }
      }
      return true;
    };
    // With alpha, g = round(n) (estimate() passes it) and |d - n| grows with
    // the step on either side of it, so once the alpha term alone loses
    // against the best so far (which only improves), it loses for every
    // further step on that side.
    const int dmax = dir.dmax;
    const int g = std::clamp(guess, 0, dmax);
    visit_d(g);
    bool up = true, down = true;
    for (int step = 1; (up && g + step <= dmax) || (down && g - step >= 0); ++step) {
      if (up && g + step <= dmax) up = visit_d(g + step) || !ctx.regularised;
      if (down && g - step >= 0) down = visit_d(g - step) || !ctx.regularised;
    }
    return best.d;  // t = 0 always fits: every neighbour has a candidate
  }

  const LightField& s_;
  Stagger st_;
  DisparityGeometry geo_;
  double alpha_;
  int64_t D_;
  const T* samples_;
  size_t stride_;
  int limit_, reach_ = 0;
  const T* end_ = nullptr;  // past the last sample: padded reads stop before it
  int padded_ = 0;          // B * C rounded up to kPad
  std::vector<int16_t> mask_;
  Direction dirs_[6];
};

template <class T, int C, int Cc>
void run(const LightField& s, const Stagger& st, const DisparityParams& p, const T* samples,
         int64_t D, const EstimateHooks& hooks, DisparityMap& K) {
  const LensletGrid& g = s.grid;
  const Estimator<T, C, Cc> est(s, st, p, samples, D);
  std::atomic<long> done{0};
  const long total = long(g.rows()) * g.cols();
  auto one = [&](int i, int j) {
    K.at(i, j) = est.estimate(i, j, K);
    const long now = ++done;
    if (hooks.progress && now % 64 == 0) hooks.progress(double(now) / total);
  };
  auto cancelled = [&] { return hooks.cancel && hooks.cancel->load(); };
  if (p.alpha == 0) {
    tbb::parallel_for(0, g.rows(), [&](int i) {
      if (cancelled()) return;
      for (int j = 0; j < g.cols(); ++j) one(i, j);
    });
    return;
  }
  // (i, j) needs (i, j-1), (i-1, j-1+s) and (i-1, j+s): all on wavefront 2i + j - 1 or less.
  for (int front = 0; front <= 2 * (g.rows() - 1) + g.cols() - 1; ++front) {
    if (cancelled()) break;
    const int lo = std::max(0, (front - (g.cols() - 1) + 1) / 2),
              hi = std::min(g.rows() - 1, front / 2);
    tbb::parallel_for(lo, hi + 1, [&](int i) { one(i, front - 2 * i); });
  }
}

}  // namespace

void Estimate(const LightField& s, const Stagger& st, const DisparityParams& p, int64_t D,
              const EstimateHooks& hooks, DisparityMap& K) {
  detail::with_samples(s.image, [&](const auto* samples) {
    using T = std::remove_cv_t<std::remove_pointer_t<decltype(samples)>>;
    switch (s.image.channels()) {
      case 1:
        return run<T, 1, 1>(s, st, p, samples, D, hooks, K);
      case 2:
        return run<T, 2, 1>(s, st, p, samples, D, hooks, K);
      case 3:
        return run<T, 3, 3>(s, st, p, samples, D, hooks, K);
      default:
        return run<T, 4, 3>(s, st, p, samples, D, hooks, K);
    }
  });
}

}  // namespace HWY_NAMESPACE
}  // namespace lf::hex
HWY_AFTER_NAMESPACE();

#if HWY_ONCE
namespace lf::hex {

HWY_EXPORT(Estimate);

DisparityMap estimate_disparity(const LightField& s, const Stagger& st, const DisparityParams& p,
                                const EstimateHooks& hooks) {
  const LensletGrid& g = s.grid;
  if (g.rows() * g.cols() < 2)
    throw InputError("the grid has a single micro image: no neighbour to estimate disparity from");
  const DisparityGeometry geo = disparity_geometry(s, p);
  const int B = geo.block;
  const int64_t maxv = s.image.bits() == 16 ? 65535 : 255;
  if (__int128(B) * B * geo.colour_channels * (maxv * kBilinearScale) * (maxv * kBilinearScale) >
      __int128(INT64_MAX))
    throw InputError("--block " + std::to_string(B) +
                     ": too large for the exact costs of a hexagonal grid at 16 bits (at most "
                     "103 for colour images)");
  const int64_t D =
      int64_t(B) * B * geo.colour_channels * (maxv * kBilinearScale) * (maxv * kBilinearScale);
  DisparityMap K(g.rows(), g.cols());
  HWY_DYNAMIC_DISPATCH(Estimate)(s, st, p, D, hooks, K);
  if (hooks.cancel && hooks.cancel->load()) throw EstimationCancelled();
  if (hooks.progress) hooks.progress(1.0);
  return K;
}

}  // namespace lf::hex
#endif  // HWY_ONCE
