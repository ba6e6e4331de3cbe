#pragma once
// Thurstone Case V scaling of paired comparisons.
//
// - pw_scale: the JOD scaling of Perez-Ortiz & Mantiuk's pwcmp (maximum
//   likelihood with its Gaussian distance prior, 'mean0' regularisation),
//   step by step as written in ../shared/notes/analysis-methods.md.
// - pw_scale_bootstrap: confidence intervals by resampling observers.
// - pw_outlier_analysis: leave-one-observer-out likelihoods and dist_L.
// - thurstone_mle: the classical unit-variance Thurstone MLE (sureal).
#include <cstddef>
#include <cstdint>
#include <vector>

#include "lfview/analysis/optimize.hpp"

namespace lf::analysis {

// 1 JOD: a distance that 75% of observers see, sigma = 1 / Phi^-1(0.75).
constexpr double kJodSigma = 1.4826;

// wins(i, j): how often condition i was preferred over j (ties count 1/2
// to each side, so entries may be fractional).
struct ComparisonMatrix {
  int n = 0;
  std::vector<double> data;  // row-major n x n
  ComparisonMatrix() = default;
  explicit ComparisonMatrix(int size) : n(size), data(static_cast<std::size_t>(size) * size, 0.0) {}
  double& operator()(int i, int j) { return data[static_cast<std::size_t>(i) * n + j]; }
  double operator()(int i, int j) const { return data[static_cast<std::size_t>(i) * n + j]; }
  ComparisonMatrix& operator+=(const ComparisonMatrix& o);
};

// Connected components of the comparison graph (i ~ j when compared at
// least once): component index per condition, 0-based, in order of first
// appearance.
std::vector<int> comparison_components(const ComparisonMatrix& d);

enum class Prior { None, Gaussian };

struct ScaleOptions {
  Prior prior = Prior::Gaussian;
  double gradient_tolerance = kLibraryGradientTolerance;  // of the minimiser (max |dE/dq|)
  std::vector<double> start;                              // initial scores; empty: all 0 (as pwcmp)
};

struct ScaleResult {
  std::vector<double> jod;  // mean 0
  int components = 1;       // > 1: pwcmp's fake ties linked them
  bool converged = false;
  double objective = 0;
};

// Throws lf::InputError for a matrix that is not square or has negative or
// non-finite entries.
ScaleResult pw_scale(const ComparisonMatrix& d, const ScaleOptions& options = {});

// pwcmp's objective E(q) (exposed for gradient tests); d must already have
// its components linked (see pw_scale).
double pw_scale_objective(const ComparisonMatrix& d, const ScaleOptions& options,
                          const std::vector<double>& q, std::vector<double>* grad);

struct BootstrapOptions {
  int resamples = 1000;
  std::uint64_t seed = 1;
  double alpha = 0.05;  // CI = [alpha/2, 1 - alpha/2] percentiles
  ScaleOptions scale;
};

struct BootstrapResult {
  std::vector<double> jod;         // point estimate: pw_scale of all data
  std::vector<double> low, high;   // percentile CI (MATLAB prctile)
  std::vector<double> covariance;  // n x n, of the bootstrap replicates
  int resamples = 0;
  // Two-tailed p-value of the difference between conditions i and j
  // (pwcmp's significance test on the bootstrap covariance).
  double p_value(int i, int j) const;
};

// per_observer[k]: observer k's own comparisons. Replicates are drawn by
// observers with replacement from a generator seeded by `seed`; the result
// depends only on the inputs and the seed (not on the thread count). The
// replicates start from the point estimate and stop at a gradient of 1e-7
// (their spread, not their last digits, makes the CI).
BootstrapResult pw_scale_bootstrap(const std::vector<ComparisonMatrix>& per_observer,
                                   const BootstrapOptions& options = {});

// One group (scene, content) of the outlier analysis: the comparisons of
// each observer who took part, and that observer's index in the list of
// all observers.
struct OutlierGroup {
  std::vector<ComparisonMatrix> matrices;
  std::vector<int> observers;
};

struct OutlierResult {
  std::vector<double> log_likelihood;  // log10, per compared pair (NaN: no data)
  std::vector<int> pairs;              // compared pairs counted per observer
  std::vector<double> dist_l;          // (Q1 - L) / IQR below Q1, else 0
};

OutlierResult pw_outlier_analysis(const std::vector<OutlierGroup>& groups, int observer_count,
                                  const ScaleOptions& options = {});

// Classical Thurstone Case V MLE, P(i > j) = Phi(v_i - v_j), minimising
// -sum wins_ij log(Phi(v_i - v_j) + epsilon) from v = 0 (sureal uses
// epsilon = 1e-8 / n); each connected component keeps mean 0.
std::vector<double> thurstone_mle(const ComparisonMatrix& wins, double epsilon);

// (v - mean) / population standard deviation.
std::vector<double> z_scores(const std::vector<double>& v);

}  // namespace lf::analysis
