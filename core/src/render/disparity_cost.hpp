#pragma once
// The exact candidate comparison of disparity estimation (spec section 5),
// shared by the fast and the reference estimator so that both decide every
// tie and near-tie the same way (see lfview/disparity.hpp).
#include <cstdint>

namespace lf::detail {

// Sign of x - a*y, exactly, for a finite a >= 0 taken as its exact binary
// value: -1, 0 or +1.
int sign_of_difference(__int128 x, __int128 y, double a);

// One micro image's cost function: cost(S, d) = S / D + alpha*|d - n| / maxd.
struct CostContext {
  int64_t D = 1;             // B * B * colour channels * maxvalue^2
  double alpha = 0;          // >= 0
  int maxd = 0;              // eq. 19
  bool regularised = false;  // alpha > 0, maxd > 0 and a left or top K exists
  int den = 2;               // n is a multiple of 1/den: 2 (two neighbours), 6 (hexagonal)
  int twice_n = 0;           // den * n: K_left + K_top, or twice the one that exists

  // den * |d - n|, an integer because n is a multiple of 1/den.
  int twice_offset(int d) const {
    return twice_n > den * d ? twice_n - den * d : den * d - twice_n;
  }
};

// Builds the context of one MI from the K of its left and top neighbours
// (negative: that neighbour does not exist).
CostContext make_cost_context(int64_t D, double alpha, int maxd, int k_left, int k_top);
// The same for n the mean of `count` (0..3) earlier neighbours' K (the
// hexagonal grid's left and two upper ones): den = 6.
CostContext make_cost_context_mean(int64_t D, double alpha, int maxd, const int* k, int count);

struct Candidate {
  int64_t ssd = 0;  // exact sum of squared sample differences
  int d = 0;        // disparity
};

// True when a comes strictly before b: lower real cost, or equal cost and a
// smaller d. A total order, so the best candidate does not depend on the
// order in which candidates are visited.
bool better(const CostContext& ctx, const Candidate& a, const Candidate& b);

// A conservative SSD limit for a candidate of disparity d against the best so
// far: any SSD above it is certainly worse (so its sum may stop early), and -1
// means that even SSD = 0 loses. INT64_MAX when nothing can be ruled out.
int64_t ssd_limit(const CostContext& ctx, const Candidate& best, int d);

}  // namespace lf::detail
