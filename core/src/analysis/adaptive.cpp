#include "lfview/analysis/adaptive.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <random>

#include "lfview/analysis/distributions.hpp"
#include "lfview/util/error.hpp"

namespace lf::analysis {
namespace {

// Inverse of a symmetric positive definite matrix by Cholesky (n is small:
// the conditions of one content).
std::vector<double> spd_inverse(std::vector<double> a, int n) {
  std::vector<double> l(static_cast<size_t>(n) * n, 0.0);
  for (int j = 0; j < n; ++j) {
    double d = a[j * n + j];
    for (int k = 0; k < j; ++k) d -= l[j * n + k] * l[j * n + k];
    if (!(d > 0)) throw InputError("adaptive: the information matrix is not positive definite");
    l[j * n + j] = std::sqrt(d);
    for (int i = j + 1; i < n; ++i) {
      double s = a[i * n + j];
      for (int k = 0; k < j; ++k) s -= l[i * n + k] * l[j * n + k];
      l[i * n + j] = s / l[j * n + j];
    }
  }
  std::vector<double> inv(static_cast<size_t>(n) * n, 0.0);
  for (int c = 0; c < n; ++c) {  // solve L L^T x = e_c
    std::vector<double> y(n, 0.0), x(n, 0.0);
    for (int i = 0; i < n; ++i) {
      double s = i == c ? 1.0 : 0.0;
      for (int k = 0; k < i; ++k) s -= l[i * n + k] * y[k];
      y[i] = s / l[i * n + i];
    }
    for (int i = n - 1; i >= 0; --i) {
      double s = y[i];
      for (int k = i + 1; k < n; ++k) s -= l[k * n + i] * x[k];
      x[i] = s / l[i * n + i];
    }
    for (int i = 0; i < n; ++i) inv[i * n + c] = x[i];
  }
  return inv;
}

double entropy_bits(double p) {
  if (p <= 0 || p >= 1) return 0;
  return -(p * std::log2(p) + (1 - p) * std::log2(1 - p));
}

}  // namespace

double ContentModel::difference_variance(int i, int j) const {
  const size_t n = jod.size();
  return covariance[i * n + i] + covariance[j * n + j] - 2 * covariance[i * n + j];
}

ContentModel fit_content_model(const ComparisonMatrix& w) {
  const int n = w.n;
  ContentModel m;
  double total = 0;
  for (double v : w.data) total += v;
  m.jod = total > 0 ? pw_scale(w).jod : std::vector<double>(n, 0.0);
  std::vector<double> info(static_cast<size_t>(n) * n, 0.0);
  for (int i = 0; i < n; ++i) info[i * n + i] = 1 / (kAdaptivePriorSd * kAdaptivePriorSd);
  for (int i = 0; i < n; ++i)
    for (int j = i + 1; j < n; ++j) {
      const double trials = w(i, j) + w(j, i);
      if (!(trials > 0)) continue;
      // Fisher information of `trials` binary answers about q_i - q_j.
      const double x = (m.jod[i] - m.jod[j]) / kJodSigma;
      const double p = std::clamp(normal_cdf(x), 1e-12, 1 - 1e-12);
      const double phi = normal_pdf(x);
      const double f = trials * phi * phi / (p * (1 - p)) / (kJodSigma * kJodSigma);
      info[i * n + i] += f, info[j * n + j] += f;
      info[i * n + j] -= f, info[j * n + i] -= f;
    }
  m.covariance = spd_inverse(info, n);
  return m;
}

double expected_information_gain(double mean, double variance) {
  // Gauss-Hermite would do as well; 61 points over +-6 sd are plenty here.
  const double sd = std::sqrt(std::max(variance, 0.0));
  const double p_mean =
      normal_cdf(mean / std::sqrt(kJodSigma * kJodSigma + std::max(variance, 0.0)));
  if (sd == 0) return 0;
  double expected = 0, weights = 0;
  for (int k = -30; k <= 30; ++k) {
    const double z = k * 0.2;
    const double w = normal_pdf(z);
    expected += w * entropy_bits(normal_cdf((mean + sd * z) / kJodSigma));
    weights += w;
  }
  return std::max(0.0, entropy_bits(p_mean) - expected / weights);
}

size_t choose_pair(const std::vector<ComparisonMatrix>& wins,
                   const std::vector<PairCandidate>& candidates, std::uint64_t tie_seed) {
  if (candidates.empty()) throw InputError("adaptive: no pair to choose from");
  std::vector<ContentModel> models;
  models.reserve(wins.size());
  for (const ComparisonMatrix& w : wins) models.push_back(fit_content_model(w));
  std::vector<size_t> order(candidates.size());
  std::iota(order.begin(), order.end(), 0);
  std::mt19937_64 rng(tie_seed);
  std::shuffle(order.begin(), order.end(), rng);
  size_t best = order.front();
  double best_gain = -1;
  for (size_t k : order) {
    const PairCandidate& c = candidates[k];
    const ContentModel& m = models.at(c.content);
    const double gain =
        expected_information_gain(m.jod[c.j] - m.jod[c.i], m.difference_variance(c.i, c.j));
    if (gain > best_gain + 1e-12) best_gain = gain, best = k;
  }
  return best;
}

}  // namespace lf::analysis
