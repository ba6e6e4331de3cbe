// The adaptive design against the random and full designs on simulated
// careful voters: same number of trials, JOD RMSE against the truth.
#include <doctest/doctest.h>

#include "lfview/analysis/adaptive.hpp"
#include "lfview/analysis/simulate.hpp"

namespace la = lf::analysis;

TEST_CASE(
    "adaptive design: its simulated JOD RMSE beats the random and full designs' over several "
    "seeds") {
  const std::vector<double> truth = {0.0, 0.4, 0.9, 1.5, 2.4, 3.5, 5.0, 7.0};
  const int trials = 112;  // two full rounds of the 56 ordered pairs
  double adaptive = 0, random = 0, full = 0;
  const int seeds = 8;
  for (int seed = 1; seed <= seeds; ++seed) {
    adaptive += la::simulated_design_rmse(la::DesignKind::Adaptive, truth, trials, seed) / seeds;
    random += la::simulated_design_rmse(la::DesignKind::Random, truth, trials, seed) / seeds;
    full += la::simulated_design_rmse(la::DesignKind::Full, truth, trials, seed) / seeds;
  }
  MESSAGE("mean JOD RMSE over " << seeds << " seeds: adaptive " << adaptive << ", random " << random
                                << ", full " << full);
  CHECK(adaptive < random);
  CHECK(adaptive < full);
}

TEST_CASE("adaptive design: expected information gain prefers close, uncertain pairs") {
  CHECK(la::expected_information_gain(0, 4) >
        la::expected_information_gain(4, 4));  // close beats far apart
  CHECK(la::expected_information_gain(0, 4) >
        la::expected_information_gain(0, 0.1));  // uncertain beats known
  CHECK(la::expected_information_gain(0, 0) == 0);
}
