#include "lfview/analysis/thurstone.hpp"

#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <string>

#include "lfview/analysis/distributions.hpp"
#include "lfview/analysis/optimize.hpp"
#include "lfview/error.hpp"

namespace lf::analysis {
namespace {

// One ordered pair (i, j) that was compared: d_ij = q_i - q_j.
struct Cell {
  int i, j;
  double wins, losses;  // D_ij, D_ji
  double n, k_prior;    // D_ij + D_ji, and D_wUA (unanimous answers moved by one)
};

std::vector<Cell> compared_cells(const ComparisonMatrix& d, const std::vector<char>& unanimous) {
  std::vector<Cell> cells;
  for (int j = 0; j < d.n; ++j)  // column-major, as MATLAB's D(nnz_d)
    for (int i = 0; i < d.n; ++i) {
      if (i == j) continue;
      const double n = d(i, j) + d(j, i);
      if (!(n > 0)) continue;
      double k = d(i, j);
      if (unanimous[static_cast<size_t>(i) * d.n + j]) k = d(i, j) == 0 ? 1 : d(i, j) - 1;
      cells.push_back({i, j, d(i, j), d(j, i), n, k});
    }
  return cells;
}

std::vector<char> unanimous_cells(const ComparisonMatrix& d) {
  std::vector<char> ua(d.data.size(), 0);
  for (int i = 0; i < d.n; ++i)
    for (int j = 0; j < d.n; ++j) {
      const bool compared = d(i, j) + d(j, i) > 0, both = d(i, j) > 0 && d(j, i) > 0;
      ua[static_cast<size_t>(i) * d.n + j] = compared && !both;
    }
  return ua;
}

void validate(const ComparisonMatrix& d) {
  if (d.n < 1 || d.data.size() != static_cast<size_t>(d.n) * d.n)
    throw InputError("comparison matrix: must be square with at least one condition");
  for (double v : d.data)
    if (!std::isfinite(v) || v < 0)
      throw InputError("comparison matrix: entries must be finite and non-negative (got " + std::to_string(v) + ")");
}

// pwcmp step 3: link disconnected components by fake ties between their
// best conditions (by the ISO 20462-style initial scores).
int link_components(ComparisonMatrix& d) {
  const std::vector<int> comp = comparison_components(d);
  const int count = comp.empty() ? 0 : *std::max_element(comp.begin(), comp.end()) + 1;
  if (count <= 1) return count;
  std::vector<double> q0(d.n, 0.0);
  for (int j = 0; j < d.n; ++j)
    for (int i = 0; i < d.n; ++i) {
      const double n = d(i, j) + d(j, i);
      const double m = n > 0 ? d(i, j) / n : 0.5;
      q0[j] += -(12 / 3.14159265358979323846 * std::asin(std::sqrt(m)) - 3) / 2;
    }
  std::vector<int> best(count, -1);
  for (int i = 0; i < d.n; ++i)
    if (best[comp[i]] < 0 || q0[i] > q0[best[comp[i]]]) best[comp[i]] = i;
  for (int a = 0; a < count; ++a)
    for (int b = a + 1; b < count; ++b) d(best[a], best[b]) = d(best[b], best[a]) = 1;
  return count;
}

double objective(const std::vector<Cell>& cells, int n, Prior prior, const std::vector<double>& q,
                 std::vector<double>* grad) {
  const size_t m_count = cells.size();
  std::vector<double> lp(m_count), lq(m_count), mp(m_count), mq(m_count);
  for (size_t m = 0; m < m_count; ++m) {
    const double z = (q[cells[m].i] - q[cells[m].j]) / kJodSigma;
    lp[m] = log_normal_cdf(z), lq[m] = log_normal_cdf(-z);
    mp[m] = inverse_mills(z), mq[m] = inverse_mills(-z);
  }
  double e = 0;
  std::vector<double> de(m_count, 0.0);  // dE / dd_m
  for (size_t m = 0; m < m_count; ++m) {
    e -= cells[m].wins * lp[m] + cells[m].losses * lq[m];
    de[m] -= (cells[m].wins * mp[m] - cells[m].losses * mq[m]) / kJodSigma;
  }
  if (prior == Prior::Gaussian && m_count > 0) {
    // a[p][m]: likelihood of distance d_m under cell p's answers, normalised
    // over m (computed in the log domain so that large n cannot underflow).
    std::vector<double> a(m_count * m_count), b(m_count * m_count), prior_m(m_count, 0.0);
    for (size_t p = 0; p < m_count; ++p) {
      const double k = cells[p].k_prior, rest = cells[p].n - cells[p].k_prior;
      double top = -std::numeric_limits<double>::infinity();
      for (size_t m = 0; m < m_count; ++m) {
        const double la = k * lp[m] + rest * lq[m];
        a[p * m_count + m] = la;
        b[p * m_count + m] = (k * mp[m] - rest * mq[m]) / kJodSigma;
        top = std::max(top, la);
      }
      double sum = 0;
      for (size_t m = 0; m < m_count; ++m) sum += a[p * m_count + m] = std::exp(a[p * m_count + m] - top);
      for (size_t m = 0; m < m_count; ++m) prior_m[m] += a[p * m_count + m] /= sum;
    }
    std::vector<double> w(m_count);
    for (size_t m = 0; m < m_count; ++m) {
      e -= std::log(prior_m[m] + 0.1);
      w[m] = 1 / (prior_m[m] + 0.1);
    }
    if (grad) {
      for (size_t p = 0; p < m_count; ++p) {
        double t = 0;
        for (size_t m = 0; m < m_count; ++m) t += w[m] * a[p * m_count + m];
        for (size_t r = 0; r < m_count; ++r)
          de[r] -= a[p * m_count + r] * b[p * m_count + r] * (w[r] - t);
      }
    }
  } else {
    e -= static_cast<double>(m_count) * std::log(1.1);  // prior 'none': constant 1
  }
  double mean = 0;
  for (double v : q) mean += v;
  mean /= n;
  e += 0.01 * mean * mean;
  if (grad) {
    grad->assign(n, 0.02 * mean / n);
    for (size_t m = 0; m < m_count; ++m) {
      (*grad)[cells[m].i] += de[m];
      (*grad)[cells[m].j] -= de[m];
    }
  }
  return e;
}

// A fast, seedable source of uniform indices in [0, k).
struct IndexDraw {
  std::mt19937_64 rng;
  explicit IndexDraw(std::uint64_t seed) : rng(seed) {}
  int operator()(int k) {
    return static_cast<int>((static_cast<unsigned __int128>(rng()) * static_cast<unsigned>(k)) >> 64);
  }
};

std::uint64_t mix_seed(std::uint64_t seed, std::uint64_t index) {
  std::uint64_t z = seed + 0x9e3779b97f4a7c15ULL * (index + 1);
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  return z ^ (z >> 31);
}

}  // namespace

ComparisonMatrix& ComparisonMatrix::operator+=(const ComparisonMatrix& o) {
  if (o.n != n) throw InputError("comparison matrices of different sizes cannot be added");
  for (size_t i = 0; i < data.size(); ++i) data[i] += o.data[i];
  return *this;
}

std::vector<int> comparison_components(const ComparisonMatrix& d) {
  std::vector<int> comp(d.n, -1);
  int next = 0;
  for (int s = 0; s < d.n; ++s) {
    if (comp[s] >= 0) continue;
    std::vector<int> stack = {s};
    comp[s] = next;
    while (!stack.empty()) {
      const int u = stack.back();
      stack.pop_back();
      for (int v = 0; v < d.n; ++v)
        if (comp[v] < 0 && d(u, v) + d(v, u) > 0) comp[v] = next, stack.push_back(v);
    }
    ++next;
  }
  return comp;
}

double pw_scale_objective(const ComparisonMatrix& d, const ScaleOptions& options, const std::vector<double>& q,
                          std::vector<double>* grad) {
  const std::vector<Cell> cells = compared_cells(d, unanimous_cells(d));
  return objective(cells, d.n, options.prior, q, grad);
}

ScaleResult pw_scale(const ComparisonMatrix& input, const ScaleOptions& options) {
  validate(input);
  ScaleResult r;
  if (input.n == 1) {
    r.jod = {0.0};
    r.converged = true;
    return r;
  }
  // Unanimous cells are found before the fake ties are added (as pwcmp).
  const std::vector<char> unanimous = unanimous_cells(input);
  ComparisonMatrix d = input;
  r.components = link_components(d);
  const std::vector<Cell> cells = compared_cells(d, unanimous);
  const int n = d.n;
  const Objective f = [&](const std::vector<double>& q, std::vector<double>* g) {
    return objective(cells, n, options.prior, q, g);
  };
  MinimizeOptions mo;
  mo.gradient_tolerance = options.gradient_tolerance;
  std::vector<double> q0(n, 0.0);
  if (options.start.size() == static_cast<size_t>(n)) q0 = options.start;
  MinimizeResult m = minimize_bfgs(f, q0, mo);
  r.jod = m.x;
  r.converged = m.converged;
  r.objective = m.value;
  return r;
}

double BootstrapResult::p_value(int i, int j) const {
  const size_t n = jod.size();
  const double v = covariance[i * n + i] + covariance[j * n + j] - 2 * covariance[i * n + j];
  const double diff = std::abs(jod[i] - jod[j]);
  if (!(v > 0)) return diff > 0 ? 0.0 : 1.0;
  return 2 * normal_cdf(-diff / std::sqrt(v));
}

BootstrapResult pw_scale_bootstrap(const std::vector<ComparisonMatrix>& per_observer, const BootstrapOptions& opt) {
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
        for (int b = 0; b < opt.resamples; ++b) s += (reps[b][i] - mean[i]) * (reps[b][j] - mean[j]);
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
    if (g.matrices.size() != g.observers.size()) throw InputError("outlier analysis: observers and matrices differ");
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
    if (r.pairs[o] > 0 && l < q1) r.dist_l[o] = iqr > 0 ? (q1 - l) / iqr : std::numeric_limits<double>::infinity();
  }
  return r;
}

std::vector<double> thurstone_mle(const ComparisonMatrix& wins, double epsilon) {
  validate(wins);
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
  MinimizeOptions mo;
  mo.gradient_tolerance = 1e-10;
  std::vector<double> v = minimize_bfgs(f, std::vector<double>(n, 0.0), mo).x;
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
