#pragma once
// Adaptive pair selection (docs/adaptive.md): the next pair is the one whose
// vote is expected to tell most about the JOD scale, under the Thurstone Case
// V model that `lfview analyze` fits (pw_scale), given every vote so far.
#include <cstdint>
#include <vector>

#include "lfview/analysis/thurstone.hpp"

namespace lf::analysis {

// A pair that may be shown: conditions i and j of one content's scale.
struct PairCandidate {
  int content = 0;
  int i = 0, j = 0;
};

// Prior standard deviation of a condition's JOD before any vote (the ridge
// that keeps the covariance finite).
inline constexpr double kAdaptivePriorSd = 3.0;

// One content's current model: the pw_scale estimate and an approximate
// covariance, (Fisher information at the estimate + I / kAdaptivePriorSd^2)^-1.
struct ContentModel {
  std::vector<double> jod;
  std::vector<double> covariance;  // n x n
  double difference_variance(int i, int j) const;
};
ContentModel fit_content_model(const ComparisonMatrix& wins);

// The mutual information (bits) between one binary answer and the JOD
// difference d ~ N(mean, variance), with P(j preferred) = Phi(d / kJodSigma):
// H(E[p]) - E[H(p)] (BALD), by quadrature.
double expected_information_gain(double mean, double variance);

// The index of the candidate with the largest expected information gain;
// ties go to the first in the order of a shuffle seeded by `tie_seed`.
// wins[c]: content c's comparison matrix (ties count 1/2 to each side).
size_t choose_pair(const std::vector<ComparisonMatrix>& wins,
                   const std::vector<PairCandidate>& candidates, std::uint64_t tie_seed);

}  // namespace lf::analysis
