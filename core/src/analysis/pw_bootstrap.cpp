// pwcmp's bootstrap of observers (confidence intervals, covariance) and its
// leave-one-observer-out outlier analysis, on top of pw_scale.
#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>

#include "lfview/analysis/distributions.hpp"
#include "lfview/analysis/thurstone.hpp"
#include "lfview/util/error.hpp"

namespace lf::analysis {
namespace {

// A fast, seedable source of uniform indices in [0, k).
struct IndexDraw {
  std::mt19937_64 rng;
  explicit IndexDraw(std::uint64_t seed) : rng(seed) {}
  int operator()(int k) {
    return static_cast<int>((static_cast<unsigned __int128>(rng()) * static_cast<unsigned>(k)) >>
                            64);
  }
};

std::uint64_t mix_seed(std::uint64_t seed, std::uint64_t index) {
  std::uint64_t z = seed + 0x9e3779b97f4a7c15ULL * (index + 1);
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  return z ^ (z >> 31);
}

}  // namespace

double BootstrapResult::p_value(int i, int j) const {
  const size_t n = jod.size();
  const double v = covariance[i * n + i] + covariance[j * n + j] - 2 * covariance[i * n + j];
  const double diff = std::abs(jod[i] - jod[j]);
  if (!(v > 0)) return diff > 0 ? 0.0 : 1.0;
  return 2 * normal_cdf(-diff / std::sqrt(v));
}

BootstrapResult pw_scale_bootstrap(const std::vector<ComparisonMatrix>& per_observer,
                                   const BootstrapOptions& opt) {
  if (per_observer.empty()) throw InputError("bootstrap: no observers");
  if (opt.resamples < 1) throw InputError("bootstrap: resamples must be at least 1");
  const int n = per_observer.front().n, k = static_cast<int>(per_observer.size());
  ComparisonMatrix all(n);
  for (const auto& m : per_observer) all += m;
  BootstrapResult r;
  r.jod = pw_scale(all, opt.scale).jod;
  r.resamples = opt.resamples;
  ScaleOptions replicate = opt.scale;
  replicate.start = r.jod;
  replicate.gradient_tolerance = std::max(opt.scale.gradient_tolerance, 1e-7);
  std::vector<std::vector<double>> reps(opt.resamples);
  tbb::parallel_for(0, opt.resamples, [&](int b) {
    IndexDraw draw(mix_seed(opt.seed, static_cast<std::uint64_t>(b)));
    ComparisonMatrix sum(n);
    for (int o = 0; o < k; ++o) sum += per_observer[draw(k)];
    reps[b] = pw_scale(sum, replicate).jod;
  });
  r.low.resize(n), r.high.resize(n);
  std::vector<double> mean(n, 0.0);
  for (int c = 0; c < n; ++c) {
    std::vector<double> col(opt.resamples);
    for (int b = 0; b < opt.resamples; ++b) col[b] = reps[b][c], mean[c] += reps[b][c];
    mean[c] /= opt.resamples;
    r.low[c] = quantile_matlab(col, opt.alpha / 2);
    r.high[c] = quantile_matlab(col, 1 - opt.alpha / 2);
  }
  r.covariance.assign(static_cast<size_t>(n) * n, 0.0);
  if (opt.resamples > 1)
    for (int i = 0; i < n; ++i)
      for (int j = 0; j < n; ++j) {
        double s = 0;
        for (int b = 0; b < opt.resamples; ++b)
          s += (reps[b][i] - mean[i]) * (reps[b][j] - mean[j]);
        r.covariance[static_cast<size_t>(i) * n + j] = s / (opt.resamples - 1);
      }
  return r;
}

OutlierResult pw_outlier_analysis(const std::vector<OutlierGroup>& groups, int observer_count,
                                  const ScaleOptions& options) {
  OutlierResult r;
  std::vector<double> sum(observer_count, 0.0);
  r.pairs.assign(observer_count, 0);
  for (const OutlierGroup& g : groups) {
    if (g.matrices.size() != g.observers.size())
      throw InputError("outlier analysis: observers and matrices differ");
    if (g.matrices.size() < 2) continue;  // nobody to compare with
    const int n = g.matrices.front().n;
    ComparisonMatrix total(n);
    for (const auto& m : g.matrices) total += m;
    std::vector<double> log_l(g.matrices.size(), 0.0);
    std::vector<int> counted(g.matrices.size(), 0);
    tbb::parallel_for(size_t{0}, g.matrices.size(), [&](size_t o) {
      ComparisonMatrix others = total;
      for (size_t c = 0; c < others.data.size(); ++c) others.data[c] -= g.matrices[o].data[c];
      for (double& v : others.data) v = std::max(0.0, v);  // rounding of fractional sums
      const std::vector<double> q = pw_scale(others, options).jod;
      const ComparisonMatrix& mine = g.matrices[o];
      for (int i = 0; i < n; ++i)
        for (int j = i + 1; j < n; ++j) {
          const double trials = mine(i, j) + mine(j, i);
          if (!(trials > 0)) continue;
          const double p = normal_cdf((q[i] - q[j]) / kJodSigma);
          const double lp = log_binomial_pmf(mine(i, j), trials, p);
          log_l[o] += std::max(lp / std::log(10.0), -200.0);
          ++counted[o];
        }
    });
    for (size_t o = 0; o < g.matrices.size(); ++o) {
      if (g.observers[o] < 0 || g.observers[o] >= observer_count)
        throw InputError("outlier analysis: observer index out of range");
      sum[g.observers[o]] += log_l[o];
      r.pairs[g.observers[o]] += counted[o];
    }
  }
  r.log_likelihood.assign(observer_count, std::numeric_limits<double>::quiet_NaN());
  std::vector<double> known;
  for (int o = 0; o < observer_count; ++o)
    if (r.pairs[o] > 0) known.push_back(r.log_likelihood[o] = sum[o] / r.pairs[o]);
  r.dist_l.assign(observer_count, 0.0);
  if (known.size() < 2) return r;
  const double q1 = quantile_matlab(known, 0.25), iqr = quantile_matlab(known, 0.75) - q1;
  for (int o = 0; o < observer_count; ++o) {
    const double l = r.log_likelihood[o];
    if (r.pairs[o] > 0 && l < q1)
      r.dist_l[o] = iqr > 0 ? (q1 - l) / iqr : std::numeric_limits<double>::infinity();
  }
  return r;
}

}  // namespace lf::analysis
