// The minimiser (NLopt's L-BFGS behind lf::analysis::minimize): its
// stopping rule, invariances and error handling as the scalings rely on them.
#include <doctest/doctest.h>

#include <cmath>
#include <stdexcept>

#include "lfview/analysis/optimize.hpp"

using namespace lf::analysis;

namespace {

// f = sum_i (i+1) (x_i - i)^2, ill-conditioned 1:8.
double bowl(const std::vector<double>& x, std::vector<double>* g) {
  double v = 0;
  for (size_t i = 0; i < x.size(); ++i) {
    const double d = x[i] - static_cast<double>(i);
    v += (i + 1.0) * d * d;
    if (g) (*g)[i] = 2 * (i + 1.0) * d;
  }
  return v;
}

}  // namespace

TEST_CASE("optimize: quadratic bowl is solved to the library's gradient tolerance") {
  const MinimizeResult r = minimize(bowl, std::vector<double>(8, 5.0));
  REQUIRE(r.converged);
  CHECK(r.gradient_norm <= kLibraryGradientTolerance);
  // |x - x*| <= |g| / (smallest curvature 2).
  for (size_t i = 0; i < 8; ++i) CHECK(std::abs(r.x[i] - static_cast<double>(i)) <= 1e-8);
  CHECK(r.evaluations < 100);
}

TEST_CASE("optimize: a looser gradient tolerance stops earlier and is met") {
  MinimizeOptions loose;
  loose.gradient_tolerance = 1e-3;
  const MinimizeResult a = minimize(bowl, std::vector<double>(8, 5.0), loose);
  const MinimizeResult b = minimize(bowl, std::vector<double>(8, 5.0));
  REQUIRE(a.converged);
  CHECK(a.gradient_norm <= 1e-3);
  CHECK(a.gradient_norm > kLibraryGradientTolerance);  // it did stop early
  CHECK(a.evaluations < b.evaluations);
}

TEST_CASE("optimize: Rosenbrock from the classical start") {
  const Objective f = [](const std::vector<double>& x, std::vector<double>* g) {
    const double a = 1 - x[0], b = x[1] - x[0] * x[0];
    if (g) (*g)[0] = -2 * a - 400 * x[0] * b, (*g)[1] = 200 * b;
    return a * a + 100 * b * b;
  };
  const MinimizeResult r = minimize(f, {-1.2, 1.0});
  REQUIRE(r.converged);
  // The smallest curvature at (1, 1) is 0.4: |x - x*| <= 1e-8 / 0.4.
  CHECK(std::abs(r.x[0] - 1) < 1e-7);
  CHECK(std::abs(r.x[1] - 1) < 1e-7);
}

TEST_CASE("optimize: a flat direction is left alone and a steep wall is survived") {
  // f(x) only depends on x0 - x1 (like the scalings, which see only
  // differences): the minimiser must not move the mean.
  const Objective f = [](const std::vector<double>& x, std::vector<double>* g) {
    const double d = x[0] - x[1];
    const double v = std::exp(3 * d) + std::exp(-d);
    if (g) (*g)[0] = 3 * std::exp(3 * d) - std::exp(-d), (*g)[1] = -(*g)[0];
    return v;
  };
  const MinimizeResult r = minimize(f, {2.0, 0.0});
  REQUIRE(r.converged);
  CHECK(r.x[0] - r.x[1] == doctest::Approx(-std::log(3.0) / 4).epsilon(1e-8));
  CHECK(r.x[0] + r.x[1] == doctest::Approx(2.0).epsilon(1e-10));
}

TEST_CASE("optimize: a non-finite region is stepped back from, an exception reaches the caller") {
  // log barrier: infinite for x <= 0, minimum at x = 1.
  const Objective barrier = [](const std::vector<double>& x, std::vector<double>* g) {
    if (g) (*g)[0] = 1 - 1 / x[0];
    return x[0] - std::log(x[0]);
  };
  const MinimizeResult r = minimize(barrier, {20.0});
  REQUIRE(r.converged);
  CHECK(std::abs(r.x[0] - 1) < 1e-7);
  const Objective throws = [](const std::vector<double>& x, std::vector<double>* g) -> double {
    if (x[0] > 3) throw std::domain_error("outside");
    if (g) (*g)[0] = 2 * (x[0] - 5);
    return (x[0] - 5) * (x[0] - 5);
  };
  CHECK_THROWS_AS(minimize(throws, {0.0}), std::domain_error);
}

TEST_CASE("optimize: numeric gradient agrees with an analytic one") {
  const Objective f = [](const std::vector<double>& x, std::vector<double>* g) {
    if (g) (*g)[0] = std::cos(x[0]) * x[1], (*g)[1] = std::sin(x[0]);
    return std::sin(x[0]) * x[1];
  };
  std::vector<double> g(2);
  f({0.3, 2.0}, &g);
  const std::vector<double> n = numeric_gradient(f, {0.3, 2.0});
  CHECK(n[0] == doctest::Approx(g[0]).epsilon(1e-8));
  CHECK(n[1] == doctest::Approx(g[1]).epsilon(1e-8));
}
