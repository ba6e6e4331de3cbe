// Exact comparison of disparity candidates: integer SSDs, and the alpha term
// compared as a rational with alpha's exact binary value. A cheap double test
// decides all but the near-ties; those go to 256-bit integer arithmetic.
#include "render/disparity_cost.hpp"

#include <array>
#include <bit>
#include <cmath>
#include <limits>

namespace lf::detail {
namespace {

using u128 = unsigned __int128;

// Just enough of a 256-bit unsigned integer for x * 2^k versus m * y * 2^k.
struct U256 {
  std::array<uint64_t, 4> limb{};  // little-endian

  static U256 from(u128 v) {
    U256 r;
    r.limb[0] = uint64_t(v);
    r.limb[1] = uint64_t(v >> 64);
    return r;
  }
  int bit_width() const {
    for (int i = 3; i >= 0; --i)
      if (limb[i]) return 64 * i + int(std::bit_width(limb[i]));
    return 0;
  }
  // Caller guarantees the product fits (bit widths add up to < 256).
  U256 times(uint64_t m) const {
    U256 r;
    u128 carry = 0;
    for (int i = 0; i < 4; ++i) {
      u128 p = u128(limb[i]) * m + carry;
      r.limb[i] = uint64_t(p);
      carry = p >> 64;
    }
    return r;
  }
  // Caller guarantees bit_width() + k < 256.
  U256 shifted_left(int k) const {
    U256 r;
    const int words = k / 64, bits = k % 64;
    for (int i = 3; i >= words; --i) {
      uint64_t v = limb[i - words] << bits;
      if (bits && i - words - 1 >= 0) v |= limb[i - words - 1] >> (64 - bits);
      r.limb[i] = v;
    }
    return r;
  }
  friend int compare(const U256& a, const U256& b) {
    for (int i = 3; i >= 0; --i)
      if (a.limb[i] != b.limb[i]) return a.limb[i] < b.limb[i] ? -1 : 1;
    return 0;
  }
};

// Sign of x - a*y for x, y >= 1 and finite a > 0, exactly.
int compare_magnitudes(u128 x, u128 y, double a) {
  int e = 0;
  const double f = std::frexp(a, &e);  // a = f * 2^e, f in [0.5, 1)
  uint64_t m = uint64_t(std::ldexp(f, 53));
  e -= 53;
  const int tz = std::countr_zero(m);
  m >>= tz;
  e += tz;                                                 // a = m * 2^e exactly, m odd and < 2^53
  U256 lhs = U256::from(x), rhs = U256::from(y).times(m);  // < 2^128 and < 2^181
  if (e >= 0) {
    if (rhs.bit_width() + e > 250) return -1;  // rhs >= 2^250 > lhs
    rhs = rhs.shifted_left(e);
  } else {
    if (lhs.bit_width() - e > 250) return 1;
    lhs = lhs.shifted_left(-e);
  }
  return compare(lhs, rhs);
}

int sign(__int128 v) {
  return v > 0 ? 1 : (v < 0 ? -1 : 0);
}

}  // namespace

int sign_of_difference(__int128 x, __int128 y, double a) {
  if (a == 0 || y == 0) return sign(x);
  const int sx = sign(x), sy = sign(y);
  if (sx != sy) return sx != 0 ? sx : -sy;
  // Same sign s: x - a*y = s * (|x| - a*|y|). A double estimate settles it
  // unless the two sides agree to about 13 digits.
  const double xd = double(x), yd = a * double(y);
  const double diff = xd - yd, tolerance = 0x1p-40 * (std::fabs(xd) + std::fabs(yd));
  if (std::isfinite(diff) && std::fabs(diff) > tolerance) return diff > 0 ? 1 : -1;
  const u128 ux = u128(sx > 0 ? x : -x), uy = u128(sy > 0 ? y : -y);
  return sx * compare_magnitudes(ux, uy, a);
}

CostContext make_cost_context(int64_t D, double alpha, int maxd, int k_left, int k_top) {
  CostContext c;
  c.D = D;
  c.alpha = alpha;
  c.maxd = maxd;
  const bool left = k_left >= 0, top = k_top >= 0;
  c.regularised = alpha > 0 && maxd > 0 && (left || top);
  if (left && top)
    c.twice_n = k_left + k_top;
  else if (left)
    c.twice_n = 2 * k_left;
  else if (top)
    c.twice_n = 2 * k_top;
  return c;
}

CostContext make_cost_context_mean(int64_t D, double alpha, int maxd, const int* k, int count) {
  CostContext c;
  c.D = D;
  c.alpha = alpha;
  c.maxd = maxd;
  c.den = 6;
  c.regularised = alpha > 0 && maxd > 0 && count > 0;
  int sum = 0;
  for (int m = 0; m < count; ++m) sum += k[m];
  if (count > 0) c.twice_n = 6 * sum / count;  // exact: 6 is a multiple of every count
  return c;
}

bool better(const CostContext& ctx, const Candidate& a, const Candidate& b) {
  int s = 0;
  if (!ctx.regularised) {
    s = a.ssd < b.ssd ? -1 : (a.ssd > b.ssd ? 1 : 0);
  } else {
    // cost_a < cost_b  <=>  den*maxd*(Sa - Sb) < alpha * D * (den|db - n| - den|da - n|)
    const int qa = ctx.twice_offset(a.d), qb = ctx.twice_offset(b.d);
    const __int128 x = __int128(ctx.den) * ctx.maxd * (__int128(a.ssd) - b.ssd);
    const __int128 y = __int128(ctx.D) * (qb - qa);
    s = sign_of_difference(x, y, ctx.alpha);
  }
  return s < 0 || (s == 0 && a.d < b.d);
}

int64_t ssd_limit(const CostContext& ctx, const Candidate& best, int d) {
  if (!ctx.regularised) return best.ssd;  // exact: a larger SSD always loses
  // The candidate loses once S > T = S_best + alpha*D*(q_best - q)/(2 maxd).
  // T is computed in double and then widened by far more than its rounding
  // error, so stopping early never drops a candidate that could win.
  const double z = ctx.alpha * double(ctx.D) * (ctx.twice_offset(best.d) - ctx.twice_offset(d)) /
                   (double(ctx.den) * ctx.maxd);
  const double t = double(best.ssd) + z;
  const double hi = t + 0x1p-30 * (double(best.ssd) + std::fabs(z)) + 2;
  if (!(hi < 0x1p62)) return std::numeric_limits<int64_t>::max();
  if (hi < 0) return -1;
  return int64_t(hi);
}

}  // namespace lf::detail
