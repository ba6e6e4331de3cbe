#include "lfview/analysis/simulate.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>

#include "lfview/analysis/adaptive.hpp"
#include "lfview/analysis/thurstone.hpp"
#include "lfview/util/error.hpp"

namespace lf::analysis {

std::string voter_kind_name(VoterKind k) {
  return k == VoterKind::Careful ? "careful" : k == VoterKind::Random ? "random" : "constant";
}

int careful_vote(double right_minus_left, double jod_per_step, std::mt19937_64& rng) {
  std::normal_distribution<double> noise(0.0, kJodSigma);
  const double z = (right_minus_left + noise(rng)) / jod_per_step;
  return static_cast<int>(std::clamp(std::lround(z), -3L, 3L));
}

long long simulated_rt_ms(VoterKind kind, std::mt19937_64& rng) {
  const double median = kind == VoterKind::Careful ? 2500 : 700;
  std::lognormal_distribution<double> rt(std::log(median), 0.35);
  return std::llround(rt(rng));
}

std::vector<VoteRecord> simulate_votes(const SimulatedPanel& panel,
                                       std::vector<VoterKind>* kinds_out) {
  const int t = static_cast<int>(panel.truth.size());
  if (t < 2) throw InputError("simulate: at least two conditions are needed");
  std::mt19937_64 rng(panel.seed);
  std::vector<VoterKind> kinds(panel.careful, VoterKind::Careful);
  kinds.insert(kinds.end(), panel.random, VoterKind::Random);
  kinds.insert(kinds.end(), panel.constant, VoterKind::Constant);
  std::shuffle(kinds.begin(), kinds.end(), rng);
  std::vector<VoteRecord> votes;
  std::uniform_int_distribution<int> any_level(-3, 3);
  for (size_t o = 0; o < kinds.size(); ++o) {
    char id[24];  // room for any size_t
    std::snprintf(id, sizeof id, "S%02zu", o + 1);
    struct Shown {
      int a, b;
      Order order;
    };
    std::vector<Shown> trials;
    for (int a = 0; a < t; ++a)
      for (int b = a + 1; b < t; ++b)
        trials.push_back({a, b, Order::XY}), trials.push_back({a, b, Order::YX});
    std::shuffle(trials.begin(), trials.end(), rng);
    int number = 0;
    for (const Shown& s : trials) {
      VoteRecord v;
      v.file = "simulated";
      v.participant = id;
      v.session = "simulated";
      v.version = "1";
      v.trial = std::to_string(++number);
      v.pair_id = "p" + std::to_string(s.a) + "-" + std::to_string(s.b);
      v.order = s.order;
      const int left = s.order == Order::XY ? s.a : s.b, right = s.order == Order::XY ? s.b : s.a;
      v.left = "c" + std::to_string(left) + ".png";
      v.right = "c" + std::to_string(right) + ".png";
      switch (kinds[o]) {
        case VoterKind::Careful:
          v.score = careful_vote(panel.truth[right] - panel.truth[left], panel.jod_per_step, rng);
          break;
        case VoterKind::Random:
          v.score = any_level(rng);
          break;
        case VoterKind::Constant:
          v.score = panel.constant_score;
          break;
      }
      v.rt_ms = simulated_rt_ms(kinds[o], rng);
      votes.push_back(std::move(v));
    }
  }
  if (kinds_out) *kinds_out = kinds;
  return votes;
}

std::string design_name(DesignKind k) {
  return k == DesignKind::Full ? "full" : k == DesignKind::Random ? "random" : "adaptive";
}

double simulated_design_rmse(DesignKind kind, const std::vector<double>& truth, int trials,
                             std::uint64_t seed, double jod_per_step) {
  const int t = static_cast<int>(truth.size());
  if (t < 2 || trials < 1) throw InputError("simulate: needs two conditions and one trial");
  std::mt19937_64 rng(seed);
  std::vector<PairCandidate> pairs;
  for (int i = 0; i < t; ++i)
    for (int j = i + 1; j < t; ++j) pairs.push_back({0, i, j});
  std::vector<ComparisonMatrix> wins(1, ComparisonMatrix(t));
  std::vector<int> shown(pairs.size(), 0);
  std::vector<std::pair<size_t, bool>> round;  // full design: (pair, swapped)
  for (int k = 0; k < trials; ++k) {
    size_t pick = 0;
    bool swapped = false;  // YX: j on the left
    switch (kind) {
      case DesignKind::Full:
        if (round.empty()) {
          for (size_t p = 0; p < pairs.size(); ++p)
            round.push_back({p, false}), round.push_back({p, true});
          std::shuffle(round.begin(), round.end(), rng);
        }
        pick = round.back().first, swapped = round.back().second;
        round.pop_back();
        break;
      case DesignKind::Random:
        pick = std::uniform_int_distribution<size_t>(0, pairs.size() - 1)(rng);
        swapped = std::bernoulli_distribution(0.5)(rng);
        break;
      case DesignKind::Adaptive:
        pick = choose_pair(wins, pairs, rng());
        swapped = shown[pick] % 2 == 1;
        break;
    }
    ++shown[pick];
    const int i = pairs[pick].i, j = pairs[pick].j;
    const int left = swapped ? j : i, right = swapped ? i : j;
    const int score = careful_vote(truth[right] - truth[left], jod_per_step, rng);
    // Normalised as the analysis does: > 0 favours j.
    const int towards_j = swapped ? -score : score;
    ComparisonMatrix& w = wins[0];
    if (towards_j > 0)
      w(j, i) += 1;
    else if (towards_j < 0)
      w(i, j) += 1;
    else
      w(i, j) += 0.5, w(j, i) += 0.5;
  }
  const std::vector<double> q = pw_scale(wins[0]).jod;
  double mean_truth = 0;
  for (double v : truth) mean_truth += v / t;
  double sq = 0;
  for (int c = 0; c < t; ++c)
    sq += (q[c] - (truth[c] - mean_truth)) * (q[c] - (truth[c] - mean_truth));
  return std::sqrt(sq / t);
}

double DesignComparison::Design::mean() const {
  double sum = 0;
  for (double r : rmse) sum += r;
  return rmse.empty() ? NAN : sum / double(rmse.size());
}

double DesignComparison::Design::min() const {
  return rmse.empty() ? NAN : *std::min_element(rmse.begin(), rmse.end());
}

double DesignComparison::Design::max() const {
  return rmse.empty() ? NAN : *std::max_element(rmse.begin(), rmse.end());
}

const DesignComparison::Design& DesignComparison::design(DesignKind kind) const {
  for (const Design& d : designs)
    if (d.kind == kind) return d;
  throw std::logic_error("design comparison without the " + design_name(kind) + " design");
}

double DesignComparison::adaptive_ratio(DesignKind other) const {
  return design(DesignKind::Adaptive).mean() / design(other).mean();
}

int DesignComparison::adaptive_lower(DesignKind other) const {
  const Design &a = design(DesignKind::Adaptive), &o = design(other);
  int lower = 0;
  for (size_t s = 0; s < a.rmse.size() && s < o.rmse.size(); ++s) lower += a.rmse[s] < o.rmse[s];
  return lower;
}

DesignComparison compare_designs(const std::vector<double>& truth, int trials, int seeds,
                                 std::uint64_t first_seed) {
  if (seeds < 1) throw InputError("simulate: at least one seed is needed");
  DesignComparison c;
  c.truth = truth, c.trials = trials, c.first_seed = first_seed;
  for (DesignKind kind : kDesignsCompared) {
    DesignComparison::Design d;
    d.kind = kind;
    for (int s = 0; s < seeds; ++s)
      d.rmse.push_back(simulated_design_rmse(kind, truth, trials, first_seed + std::uint64_t(s)));
    c.designs.push_back(std::move(d));
  }
  return c;
}

}  // namespace lf::analysis
