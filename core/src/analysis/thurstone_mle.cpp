// The classical Thurstone Case V MLE (unit variance, as Netflix sureal) and
// z-scores, for comparisons with published scales.
#include <algorithm>
#include <cmath>

#include "lfview/analysis/distributions.hpp"
#include "lfview/analysis/optimize.hpp"
#include "lfview/analysis/thurstone.hpp"
#include "lfview/util/error.hpp"

namespace lf::analysis {

std::vector<double> thurstone_mle(const ComparisonMatrix& wins, double epsilon) {
  if (wins.n < 1 || wins.data.size() != static_cast<size_t>(wins.n) * wins.n)
    throw InputError("comparison matrix: must be square with at least one condition");
  for (double v : wins.data)
    if (!std::isfinite(v) || v < 0)
      throw InputError("comparison matrix: entries must be finite and non-negative");
  const int n = wins.n;
  const Objective f = [&](const std::vector<double>& v, std::vector<double>* g) {
    double e = 0;
    if (g) g->assign(n, 0.0);
    for (int i = 0; i < n; ++i)
      for (int j = 0; j < n; ++j) {
        const double a = wins(i, j);
        if (i == j || a == 0) continue;
        const double d = v[i] - v[j], p = normal_cdf(d) + epsilon;
        e -= a * std::log(p);
        if (g) {
          const double s = a * normal_pdf(d) / p;
          (*g)[i] -= s, (*g)[j] += s;
        }
      }
    return e;
  };
  std::vector<double> v = minimize(f, std::vector<double>(n, 0.0)).x;
  // The likelihood only sees differences: fix each component's mean at 0.
  const std::vector<int> comp = comparison_components(wins);
  const int count = n ? *std::max_element(comp.begin(), comp.end()) + 1 : 0;
  std::vector<double> mean(count, 0.0), size(count, 0.0);
  for (int i = 0; i < n; ++i) mean[comp[i]] += v[i], size[comp[i]] += 1;
  for (int i = 0; i < n; ++i) v[i] -= mean[comp[i]] / size[comp[i]];
  return v;
}

std::vector<double> z_scores(const std::vector<double>& v) {
  if (v.empty()) return {};
  double mean = 0;
  for (double x : v) mean += x;
  mean /= static_cast<double>(v.size());
  double var = 0;
  for (double x : v) var += (x - mean) * (x - mean);
  const double sd = std::sqrt(var / static_cast<double>(v.size()));
  std::vector<double> z(v.size());
  for (size_t i = 0; i < v.size(); ++i) z[i] = sd > 0 ? (v[i] - mean) / sd : 0.0;
  return z;
}

}  // namespace lf::analysis
