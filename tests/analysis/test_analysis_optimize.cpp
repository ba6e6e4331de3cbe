// The BFGS minimiser with its Wolfe line search.
#include <doctest/doctest.h>

#include <cmath>

#include "lfview/analysis/optimize.hpp"

using namespace lf::analysis;

TEST_CASE("optimize: quadratic bowl is solved to the tolerance") {
  // f = sum_i (i+1) (x_i - i)^2, ill-conditioned 1:8.
  const Objective f = [](const std::vector<double>& x, std::vector<double>* g) {
    double v = 0;
    for (size_t i = 0; i < x.size(); ++i) {
      const double d = x[i] - static_cast<double>(i);
      v += (i + 1.0) * d * d;
      if (g) (*g)[i] = 2 * (i + 1.0) * d;
    }
    return v;
  };
  const MinimizeResult r = minimize_bfgs(f, std::vector<double>(8, 5.0));
  REQUIRE(r.converged);
  for (size_t i = 0; i < 8; ++i)
    CHECK(r.x[i] == doctest::Approx(static_cast<double>(i)).epsilon(1e-9));
  CHECK(r.iterations < 60);
}

TEST_CASE("optimize: Rosenbrock from the classical start") {
  const Objective f = [](const std::vector<double>& x, std::vector<double>* g) {
    const double a = 1 - x[0], b = x[1] - x[0] * x[0];
    if (g) (*g)[0] = -2 * a - 400 * x[0] * b, (*g)[1] = 200 * b;
    return a * a + 100 * b * b;
  };
  const MinimizeResult r = minimize_bfgs(f, {-1.2, 1.0});
  REQUIRE(r.converged);
  CHECK(r.x[0] == doctest::Approx(1).epsilon(1e-8));
  CHECK(r.x[1] == doctest::Approx(1).epsilon(1e-8));
}

TEST_CASE("optimize: a flat direction is left alone and a steep wall is survived") {
  // log-sum-exp style objective with a translation invariance: f(x) only
  // depends on x0 - x1; BFGS must not move the mean.
  const Objective f = [](const std::vector<double>& x, std::vector<double>* g) {
    const double d = x[0] - x[1];
    const double v = std::exp(3 * d) + std::exp(-d);
    if (g) (*g)[0] = 3 * std::exp(3 * d) - std::exp(-d), (*g)[1] = -(*g)[0];
    return v;
  };
  const MinimizeResult r = minimize_bfgs(f, {2.0, 0.0});
  REQUIRE(r.converged);
  CHECK(r.x[0] - r.x[1] == doctest::Approx(-std::log(3.0) / 4).epsilon(1e-8));
  CHECK(r.x[0] + r.x[1] == doctest::Approx(2.0).epsilon(1e-10));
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
