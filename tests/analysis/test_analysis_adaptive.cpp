// The adaptive design against the random and full designs on simulated
// careful voters: same number of trials, JOD RMSE against the truth.
#include <doctest/doctest.h>

#include "lfview/analysis/adaptive.hpp"
#include "lfview/analysis/simulate.hpp"

namespace la = lf::analysis;

TEST_CASE(
    "adaptive design: its simulated JOD RMSE beats the random and full designs' over several "
    "seeds") {
  const int trials = 112;  // two full rounds of the 56 ordered pairs
  const int seeds = 8;
  const la::DesignComparison c = la::compare_designs(la::kDesignTruth, trials, seeds, 1);
  REQUIRE(c.designs.size() == 3);
  for (const auto& d : c.designs) {
    REQUIRE(d.rmse.size() == size_t(seeds));
    // Each seed's value is that design's own simulation with that seed.
    CHECK(d.rmse[3] == la::simulated_design_rmse(d.kind, la::kDesignTruth, trials, 4));
  }
  MESSAGE("mean JOD RMSE over " << seeds << " seeds: adaptive "
                                << c.design(la::DesignKind::Adaptive).mean() << ", random "
                                << c.design(la::DesignKind::Random).mean() << ", full "
                                << c.design(la::DesignKind::Full).mean());
  CHECK(c.adaptive_ratio(la::DesignKind::Random) < 1);
  CHECK(c.adaptive_ratio(la::DesignKind::Full) < 1);
  CHECK(c.adaptive_ratio(la::DesignKind::Adaptive) == 1);
  // Not only on average: in most seeds.
  CHECK(c.adaptive_lower(la::DesignKind::Random) >= seeds * 3 / 4);
  CHECK(c.adaptive_lower(la::DesignKind::Full) >= seeds * 3 / 4);
  CHECK(c.adaptive_lower(la::DesignKind::Adaptive) == 0);
}

TEST_CASE("adaptive design: expected information gain prefers close, uncertain pairs") {
  CHECK(la::expected_information_gain(0, 4) >
        la::expected_information_gain(4, 4));  // close beats far apart
  CHECK(la::expected_information_gain(0, 4) >
        la::expected_information_gain(0, 0.1));  // uncertain beats known
  CHECK(la::expected_information_gain(0, 0) == 0);
}
