#pragma once
// Unconstrained minimisation for the maximum-likelihood scalings: NLopt's
// limited-memory BFGS (Luksan's, NLOPT_LD_LBFGS) on an objective with an
// analytic gradient. docs/optimizer.md says why this library and what
// precision it reaches on the published data.
#include <functional>
#include <string>
#include <vector>

namespace lf::analysis {

// Returns f(x); when grad is not null, also writes the gradient into it
// (resized by the caller to x.size()).
using Objective = std::function<double(const std::vector<double>& x, std::vector<double>* grad)>;

// NLopt's L-BFGS stops by itself at max |g_i| <= 1e-8 (fixed in the library):
// a smaller tolerance counts as this one, a larger one stops it earlier.
inline constexpr double kLibraryGradientTolerance = 1e-8;

struct MinimizeOptions {
  double gradient_tolerance = kLibraryGradientTolerance;  // stop when max |g_i| falls below
  int max_evaluations = 20000;
};

struct MinimizeResult {
  std::vector<double> x;
  double value = 0;
  double gradient_norm = 0;  // max |g_i| at x
  int evaluations = 0;
  // The gradient reached the tolerance, or the objective stopped changing
  // in double precision (the rounding floor) with x and f finite.
  bool converged = false;
  std::string message;
};

MinimizeResult minimize(const Objective& f, std::vector<double> x0,
                        const MinimizeOptions& options = {});

// Central-difference gradient, for checking analytic gradients in tests.
std::vector<double> numeric_gradient(const Objective& f, const std::vector<double>& x,
                                     double h = 1e-6);

}  // namespace lf::analysis
