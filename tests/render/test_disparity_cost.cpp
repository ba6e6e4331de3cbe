// The exact candidate comparison of disparity estimation.
#include <doctest/doctest.h>

#include <cmath>
#include <initializer_list>

#include "render/disparity_cost.hpp"

using lf::detail::Candidate;
using lf::detail::sign_of_difference;

TEST_CASE("sign_of_difference is exact at ties and one unit either side") {
  CHECK(sign_of_difference(3, 6, 0.5) == 0);
  CHECK(sign_of_difference(4, 6, 0.5) == 1);
  CHECK(sign_of_difference(2, 6, 0.5) == -1);
  CHECK(sign_of_difference(3, 6, std::nextafter(0.5, 1.0)) == -1);
  CHECK(sign_of_difference(3, 6, std::nextafter(0.5, 0.0)) == 1);
  CHECK(sign_of_difference(-3, -6, 0.5) == 0);
  CHECK(sign_of_difference(-3, 6, 0.5) == -1);
  CHECK(sign_of_difference(0, -6, 0.5) == 1);
  CHECK(sign_of_difference(5, 0, 0.5) == 1);
  CHECK(sign_of_difference(-5, 7, 0.0) == -1);
  // Beyond double precision: 2^100 + 1 versus 0.5 * 2^101.
  const __int128 big = __int128(1) << 100;
  CHECK(sign_of_difference(big + 1, big * 2, 0.5) == 1);
  CHECK(sign_of_difference(big - 1, big * 2, 0.5) == -1);
  CHECK(sign_of_difference(big, big * 2, 0.5) == 0);
  // 0.1 is not 1/10 in binary: 10 * 0.1(double) is slightly above 1.
  CHECK(sign_of_difference(1, 10, 0.1) == -1);
  // Extreme alphas.
  CHECK(sign_of_difference(big, 1, 1e300) == -1);
  CHECK(sign_of_difference(1, big, 1e-300) == 1);
  CHECK(sign_of_difference(1, 1, 5e-324) == 1);
}

TEST_CASE("better(): lower real cost wins, exact ties go to the smaller d") {
  // D = 8, maxd = 2, alpha = 0.5, n = 1: cost = S/8 + 0.5 * |d - 1| / 2.
  const auto ctx = lf::detail::make_cost_context(8, 0.5, 2, 1, 1);
  REQUIRE(ctx.regularised);
  // d = 1: S = 2 -> 0.25.  d = 2: S = 0 -> 0.25.  A tie: d = 1 wins.
  CHECK(lf::detail::better(ctx, Candidate{2, 1}, Candidate{0, 2}));
  CHECK_FALSE(lf::detail::better(ctx, Candidate{0, 2}, Candidate{2, 1}));
  CHECK(lf::detail::better(ctx, Candidate{0, 2}, Candidate{3, 1}));
  // Unregularised: SSD, then d.
  const auto plain = lf::detail::make_cost_context(8, 0.0, 2, 1, 1);
  CHECK(lf::detail::better(plain, Candidate{5, 3}, Candidate{5, 4}));
  CHECK(lf::detail::better(plain, Candidate{4, 9}, Candidate{5, 0}));
  // MI (0, 0) has no left or top K: no alpha term.
  CHECK_FALSE(lf::detail::make_cost_context(8, 0.5, 2, -1, -1).regularised);
  // One neighbour: n = K of that one.
  CHECK(lf::detail::make_cost_context(8, 0.5, 2, -1, 3).twice_n == 6);
  CHECK(lf::detail::make_cost_context(8, 0.5, 2, 2, 3).twice_n == 5);
}

TEST_CASE("ssd_limit never rules out a candidate that could still win") {
  const auto ctx = lf::detail::make_cost_context(729 * 3 * 65025, 0.0625, 24, 7, 8);
  const Candidate best{123456, 7};
  for (int d = 0; d <= 24; ++d) {
    const int64_t limit = lf::detail::ssd_limit(ctx, best, d);
    for (int64_t s : {limit + 1, limit + 2, limit + 1000})
      if (s >= 0) CHECK_FALSE(lf::detail::better(ctx, Candidate{s, d}, best));
    if (limit < 0) CHECK_FALSE(lf::detail::better(ctx, Candidate{0, d}, best));
  }
}
