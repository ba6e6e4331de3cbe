// Thurstone Case V scaling: pwcmp's JOD scaling, its bootstrap and outlier
// analysis, and the classical MLE, with outside checks on published data.
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <random>

#include "analysis/pc_datasets.hpp"
#include "lfview/analysis/distributions.hpp"
#include "lfview/analysis/optimize.hpp"
#include "lfview/analysis/thurstone.hpp"
#include "lfview/util/error.hpp"
#include "support/skip.hpp"

using namespace lf::analysis;

namespace {

ComparisonMatrix matrix(int n, std::initializer_list<double> values) {
  ComparisonMatrix m(n);
  m.data.assign(values.begin(), values.end());
  return m;
}

// Observers who each compare every pair of conditions `reps` times,
// choosing with the Thurstone probability of the true JOD scores.
std::vector<ComparisonMatrix> simulate(const std::vector<double>& truth, int observers, int reps,
                                       unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(0, 1);
  const int n = static_cast<int>(truth.size());
  std::vector<ComparisonMatrix> out;
  for (int o = 0; o < observers; ++o) {
    ComparisonMatrix m(n);
    for (int i = 0; i < n; ++i)
      for (int j = i + 1; j < n; ++j)
        for (int r = 0; r < reps; ++r) {
          const double p = normal_cdf((truth[i] - truth[j]) / kJodSigma);
          if (u(rng) < p)
            m(i, j) += 1;
          else
            m(j, i) += 1;
        }
    out.push_back(m);
  }
  return out;
}

std::vector<double> centred(std::vector<double> v) {
  double mean = 0;
  for (double x : v) mean += x;
  mean /= static_cast<double>(v.size());
  for (double& x : v) x -= mean;
  return v;
}

ScaleOptions without_prior() {
  ScaleOptions o;
  o.prior = Prior::None;
  return o;
}

}  // namespace

TEST_CASE("thurstone: pwcmp objective gradient matches finite differences") {
  const ComparisonMatrix d = matrix(4, {0, 7, 2, 0, 3, 0, 6, 1, 1, 2, 0, 0, 5, 4, 9, 0});
  for (Prior prior : {Prior::None, Prior::Gaussian}) {
    ScaleOptions o;
    o.prior = prior;
    const Objective f = [&](const std::vector<double>& q, std::vector<double>* g) {
      return pw_scale_objective(d, o, q, g);
    };
    const std::vector<double> q = {0.3, -0.8, 1.1, 0.2};
    std::vector<double> g(4);
    f(q, &g);
    const std::vector<double> n = numeric_gradient(f, q, 1e-5);
    for (int i = 0; i < 4; ++i) CHECK(g[i] == doctest::Approx(n[i]).epsilon(1e-6));
  }
}

TEST_CASE("thurstone: two conditions without prior give sigma * Phi^-1 of the share") {
  // 30 of 40 prefer condition 1: the distance is exactly 1 JOD.
  const ScaleResult r = pw_scale(matrix(2, {0, 10, 30, 0}), without_prior());
  REQUIRE(r.converged);
  CHECK(r.jod[1] - r.jod[0] == doctest::Approx(kJodSigma * normal_quantile(0.75)).epsilon(1e-6));
  CHECK(r.jod[0] + r.jod[1] == doctest::Approx(0).epsilon(1e-7));
}

TEST_CASE("thurstone: JOD without prior equals sigma times the classical Thurstone MLE") {
  const ComparisonMatrix d = matrix(3, {0, 7, 9, 3, 0, 6, 2, 4, 0});
  const std::vector<double> jod = pw_scale(d, without_prior()).jod;
  const std::vector<double> psi = thurstone_mle(d, 0.0);
  for (int i = 0; i < 3; ++i) CHECK(jod[i] == doctest::Approx(kJodSigma * psi[i]).epsilon(1e-6));
}

TEST_CASE("thurstone: unanimous pairs stay finite with the prior") {
  // A chain 0 < 1 < 2 < 3 of split votes, and 3 over 0 unanimously: the
  // plain MLE would push 3 - 0 to infinity; the prior keeps it near what the
  // other pairs support.
  ComparisonMatrix d(4);
  d(1, 0) = 14, d(0, 1) = 6, d(2, 1) = 13, d(1, 2) = 7, d(3, 2) = 15, d(2, 3) = 5, d(3, 0) = 20;
  const ScaleResult r = pw_scale(d);
  REQUIRE(r.converged);
  for (double v : r.jod) CHECK(std::isfinite(v));
  CHECK(r.jod[3] > r.jod[2]);
  CHECK(r.jod[3] - r.jod[0] < 5);
  CHECK(r.jod[3] - r.jod[0] > 1);
  // Fully unanimous data has no finite optimum at all; the answer must
  // still be finite and ordered (the distance is only a lower bound).
  const ScaleResult u = pw_scale(matrix(3, {0, 20, 20, 0, 0, 20, 0, 0, 0}));
  for (double v : u.jod) CHECK(std::isfinite(v));
  CHECK(u.jod[0] > u.jod[1]);
  CHECK(u.jod[1] > u.jod[2]);
}

TEST_CASE("thurstone: disconnected components are linked and reported") {
  const ScaleResult r = pw_scale(matrix(4, {0, 6, 0, 0, 2, 0, 0, 0, 0, 0, 0, 5, 0, 0, 3, 0}));
  CHECK(r.components == 2);
  for (double v : r.jod) CHECK(std::isfinite(v));
  CHECK(comparison_components(matrix(3, {0, 1, 0, 0, 0, 0, 0, 0, 0})) == std::vector<int>{0, 0, 1});
}

TEST_CASE("thurstone: bad matrices are refused") {
  CHECK_THROWS_AS(pw_scale(matrix(2, {0, -1, 2, 0})), lf::InputError);
  CHECK_THROWS_AS(pw_scale(matrix(2, {0, NAN, 2, 0})), lf::InputError);
}

TEST_CASE(
    "thurstone: simulated votes are recovered within the bootstrap CIs, which shrink with N") {
  const std::vector<double> truth = centred({0.0, 0.6, 1.3, 2.0, 3.2});
  int inside = 0, total = 0;
  for (unsigned seed : {11u, 12u, 13u}) {
    const auto obs = simulate(truth, 30, 2, seed);
    BootstrapOptions bo;
    bo.resamples = 200;
    bo.seed = seed;
    const BootstrapResult small = pw_scale_bootstrap(obs, bo);
    for (size_t c = 0; c < truth.size(); ++c) {
      inside += truth[c] >= small.low[c] && truth[c] <= small.high[c];
      ++total;
      CHECK(small.low[c] <= small.jod[c]);
      CHECK(small.jod[c] <= small.high[c]);
    }
    // Four times the observers: narrower intervals for every condition.
    const auto more = simulate(truth, 120, 2, seed + 100);
    const BootstrapResult big = pw_scale_bootstrap(more, bo);
    for (size_t c = 0; c < truth.size(); ++c)
      CHECK(big.high[c] - big.low[c] < small.high[c] - small.low[c]);
  }
  // 95% intervals: nearly all of the 15 true scores lie inside.
  CHECK(inside >= 13);
}

TEST_CASE("thurstone: the bootstrap is reproducible from its seed and significance is two-tailed") {
  const auto obs = simulate({0, 0.5, 2}, 12, 1, 5);
  BootstrapOptions bo;
  bo.resamples = 60;
  bo.seed = 99;
  const BootstrapResult a = pw_scale_bootstrap(obs, bo), b = pw_scale_bootstrap(obs, bo);
  CHECK(a.low == b.low);
  CHECK(a.high == b.high);
  bo.seed = 100;
  CHECK(pw_scale_bootstrap(obs, bo).low != a.low);
  CHECK(a.p_value(0, 0) == doctest::Approx(1.0));
  CHECK(a.p_value(0, 2) < a.p_value(0, 1));
}

TEST_CASE(
    "thurstone: outside check, pwcmp tone-mapping data: the outlier analysis finds bab and M02") {
  if (!pctest::present("pwcmp_ex3_tmo_cmp_data.csv")) {
    LFTEST_SKIP("../shared/data/pc/pwcmp_ex3_tmo_cmp_data.csv is missing");
  }
  const auto choices = pctest::tone_mapping_choices();
  const auto conds =
      pctest::unique_sorted(choices, [](const pctest::Choice& c, auto& m) { m[c.a], m[c.b]; });
  const auto scenes =
      pctest::unique_sorted(choices, [](const pctest::Choice& c, auto& m) { m[c.group]; });
  const auto observers =
      pctest::unique_sorted(choices, [](const pctest::Choice& c, auto& m) { m[c.observer]; });
  REQUIRE(choices.size() == 1213);
  REQUIRE(observers.size() == 18);
  const int n = static_cast<int>(conds.size());
  std::vector<OutlierGroup> groups;
  for (const auto& scene : scenes) {
    OutlierGroup g;
    for (size_t o = 0; o < observers.size(); ++o) {
      ComparisonMatrix m(n);
      bool any = false;
      for (const auto& c : choices)
        if (c.group == scene && c.observer == observers[o]) {
          const int a = pctest::index_of(conds, c.a), b = pctest::index_of(conds, c.b);
          if (c.a_selected)
            m(a, b) += 1;
          else
            m(b, a) += 1;
          any = true;
        }
      if (any) g.matrices.push_back(m), g.observers.push_back(static_cast<int>(o));
    }
    groups.push_back(g);
  }
  const OutlierResult r = pw_outlier_analysis(groups, static_cast<int>(observers.size()));
  std::string flagged, all;
  for (size_t o = 0; o < observers.size(); ++o) {
    all += observers[o] + "=" + std::to_string(r.dist_l[o]) + " ";
    if (r.dist_l[o] > 1.5) flagged += observers[o] + " ";
  }
  INFO("dist_L: " << all);
  CHECK(flagged == "M02 bab ");
}

TEST_CASE(
    "thurstone: outside check, sureal's sharpening data: classical Thurstone scores to 1e-5") {
  if (!pctest::present("lukas_sharpening_pc.csv")) {
    LFTEST_SKIP("../shared/data/pc/lukas_sharpening_pc.csv is missing");
  }
  const auto choices = pctest::sharpening_choices();
  REQUIRE(choices.size() == 2128);
  const auto conds =
      pctest::unique_sorted(choices, [](const pctest::Choice& c, auto& m) { m[c.a], m[c.b]; });
  REQUIRE(conds.size() == 40);
  const int n = 40;
  ComparisonMatrix wins(n);
  for (const auto& c : choices) {
    const int a = pctest::index_of(conds, c.a), b = pctest::index_of(conds, c.b);
    if (c.a_selected)
      wins(a, b) += 1;
    else
      wins(b, a) += 1;
  }
  const std::vector<double> z = z_scores(thurstone_mle(wins, 1e-8 / n));
  CHECK(std::abs(z[pctest::index_of(conds, "Caps1")] - 0.3791409) < 1e-5);
  CHECK(std::abs(z[pctest::index_of(conds, "barba8")] - (-0.4100627)) < 1e-5);
}
