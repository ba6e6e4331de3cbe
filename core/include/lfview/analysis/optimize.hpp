#pragma once
// Unconstrained minimisation for the maximum-likelihood scalings: BFGS
// (quasi-Newton) with a line search that enforces the strong Wolfe
// conditions, on an objective with an analytic gradient.
#include <functional>
#include <string>
#include <vector>

namespace lf::analysis {

// Returns f(x); when grad is not null, also writes the gradient into it
// (resized by the caller to x.size()).
using Objective = std::function<double(const std::vector<double>& x, std::vector<double>* grad)>;

struct MinimizeOptions {
  int max_iterations = 1000;
  double gradient_tolerance = 1e-9;  // stop when max |g_i| falls below
  double step_tolerance = 1e-15;     // ... or the step (relative to |x|) does
};

struct MinimizeResult {
  std::vector<double> x;
  double value = 0;
  double gradient_norm = 0;  // max |g_i| at x
  int iterations = 0;
  bool converged = false;  // gradient_norm <= gradient_tolerance
  std::string message;
};

MinimizeResult minimize_bfgs(const Objective& f, std::vector<double> x0,
                             const MinimizeOptions& options = {});

// Central-difference gradient, for checking analytic gradients in tests.
std::vector<double> numeric_gradient(const Objective& f, const std::vector<double>& x,
                                     double h = 1e-6);

}  // namespace lf::analysis
