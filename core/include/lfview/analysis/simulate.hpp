#pragma once
// Simulated observers for tests and the bench (docs/analysis.md,
// "Simulated panels"): careful voters follow a Thurstone Case V model of a
// known JOD scale; careless ones vote at random or always the same. The votes
// come out as votes-file records, so they go through the whole analysis.
#include <cstdint>
#include <random>
#include <string>
#include <vector>

#include "lfview/analysis/votes.hpp"

namespace lf::analysis {

enum class VoterKind { Careful, Random, Constant };
std::string voter_kind_name(VoterKind kind);

struct SimulatedPanel {
  std::vector<double> truth;  // the true JOD of each condition (one content)
  int careful = 18, random = 1, constant = 1;
  double jod_per_step = 1.0;  // a careful voter moves one scale level per JOD perceived
  int constant_score = 3;     // what a constant voter always votes
  std::uint64_t seed = 1;
};

// A careful voter's vote on a pair whose right image is `right_minus_left`
// JOD better: the perceived difference d + N(0, kJodSigma^2) (so the right
// image is preferred with probability Phi(d / kJodSigma), 1 JOD = 75 %),
// divided by jod_per_step, rounded and clamped to -3..3.
int careful_vote(double right_minus_left, double jod_per_step, std::mt19937_64& rng);
// A response time: careful voters take about 2.5 s, careless ones 0.7 s (log-normal).
long long simulated_rt_ms(VoterKind kind, std::mt19937_64& rng);

// Every participant judges every pair of conditions in both orders (a full
// design), in a shuffled order. Participants are S01, S02, ...; `kinds`
// receives each one's kind (careless voters at seeded random places).
// Images are "c0.png", "c1.png", ...; the votes' session is "simulated".
std::vector<VoteRecord> simulate_votes(const SimulatedPanel& panel,
                                       std::vector<VoterKind>* kinds = nullptr);

// Designs compared by simulation (`lfview simulate designs`, docs/adaptive.md):
// `trials` votes of careful voters on the conditions of `truth`.
// - Full: every ordered pair once per round (a shuffled round after round), cut at `trials`;
// - Random: each trial a uniformly drawn pair in a random order;
// - Adaptive: each trial choose_pair() on all votes so far, orders alternating per pair.
// Returns the RMSE between pw_scale of all the votes and the truth (both mean 0), in JOD.
enum class DesignKind { Full, Random, Adaptive };
std::string design_name(DesignKind kind);
double simulated_design_rmse(DesignKind kind, const std::vector<double>& truth, int trials,
                             std::uint64_t seed, double jod_per_step = 1.0);

// The default truth of the comparison: 8 conditions, close pairs at the
// bottom, far ones at the top (docs/adaptive.md).
inline const std::vector<double> kDesignTruth = {0, 0.4, 0.9, 1.5, 2.4, 3.5, 5, 7};

// Every design on the same `seeds` seeds (first_seed, first_seed + 1, ...)
// at one number of trials: the RMSE of each seed, and the adaptive design
// against the others (`lfview simulate designs`, the bench's design rows).
struct DesignComparison {
  std::vector<double> truth;
  int trials = 0;
  std::uint64_t first_seed = 1;
  // One entry per design, in the order of kDesignsCompared; rmse[s] is seed first_seed + s.
  struct Design {
    DesignKind kind = DesignKind::Adaptive;
    std::vector<double> rmse;
    double mean() const;
    double min() const;
    double max() const;
  };
  std::vector<Design> designs;
  const Design& design(DesignKind kind) const;
  // Mean adaptive RMSE over the mean RMSE of `other` (< 1: adaptive closer to the truth).
  double adaptive_ratio(DesignKind other) const;
  // Seeds where the adaptive design's RMSE is below the other's.
  int adaptive_lower(DesignKind other) const;
};
inline constexpr DesignKind kDesignsCompared[] = {DesignKind::Adaptive, DesignKind::Random,
                                                  DesignKind::Full};
DesignComparison compare_designs(const std::vector<double>& truth, int trials, int seeds,
                                 std::uint64_t first_seed = 1);

}  // namespace lf::analysis
