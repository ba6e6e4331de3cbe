#include "lfview/analysis/thurstone.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "lfview/analysis/distributions.hpp"
#include "lfview/analysis/optimize.hpp"
#include "lfview/util/error.hpp"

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
      throw InputError("comparison matrix: entries must be finite and non-negative (got " +
                       std::to_string(v) + ")");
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
      for (size_t m = 0; m < m_count; ++m)
        sum += a[p * m_count + m] = std::exp(a[p * m_count + m] - top);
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

double pw_scale_objective(const ComparisonMatrix& d, const ScaleOptions& options,
                          const std::vector<double>& q, std::vector<double>* grad) {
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
  MinimizeResult m = minimize(f, q0, mo);
  r.jod = m.x;
  r.converged = m.converged;
  r.objective = m.value;
  return r;
}

}  // namespace lf::analysis
