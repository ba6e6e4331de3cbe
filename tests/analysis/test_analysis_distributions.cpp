// Distributions behind the paired-comparison statistics, against values
// published in tables (R's pnorm/qnorm/pf/qtukey give the same digits).
#include <doctest/doctest.h>

#include <cmath>

#include "lfview/analysis/distributions.hpp"

using namespace lf::analysis;

TEST_CASE("distributions: normal CDF, log-CDF, quantile and Mills ratio") {
  CHECK(normal_cdf(0) == doctest::Approx(0.5));
  CHECK(normal_cdf(1.959963984540054) == doctest::Approx(0.975).epsilon(1e-12));
  CHECK(normal_cdf(-3) == doctest::Approx(0.0013498980316301).epsilon(1e-10));
  for (double p : {1e-300, 1e-12, 0.001, 0.02425, 0.1, 0.5, 0.75, 0.9, 0.975, 0.999999}) {
    const double x = normal_quantile(p);
    CHECK(normal_cdf(x) == doctest::Approx(p).epsilon(1e-12));
  }
  CHECK(normal_quantile(0.75) == doctest::Approx(0.6744897501960817).epsilon(1e-14));
  CHECK(1 / normal_quantile(0.75) == doctest::Approx(1.4826).epsilon(1e-4));  // the JOD sigma
  // log Phi stays finite and continuous across the switch to the series.
  CHECK(std::isfinite(log_normal_cdf(-40)));
  // The tail series agrees with the direct formula where both work.
  for (double x : {-30.5, -33.0, -37.0})
    CHECK(log_normal_cdf(x) == doctest::Approx(std::log(normal_cdf(x))).epsilon(1e-12));
  CHECK(log_normal_cdf(-5) == doctest::Approx(std::log(2.866515718791939e-07)).epsilon(1e-12));
  for (double x : {-30.5, -33.0, -37.0})
    CHECK(inverse_mills(x) == doctest::Approx(normal_pdf(x) / normal_cdf(x)).epsilon(1e-10));
  CHECK(inverse_mills(0) == doctest::Approx(2 * 0.3989422804014327));
  CHECK(std::isfinite(inverse_mills(-1e5)));
}

TEST_CASE("distributions: incomplete beta and the F distribution") {
  CHECK(regularized_beta(1, 1, 0.3) == doctest::Approx(0.3));
  CHECK(regularized_beta(2, 3, 0.4) ==
        doctest::Approx(0.5248).epsilon(1e-12));  // 1 - (1-x)^3 (1+3x)... exact
  CHECK(regularized_beta(0.5, 0.5, 0.5) == doctest::Approx(0.5));
  // F(2, 8): P(F > 4.459) = 0.05 (table value), P(F > 8.649) = 0.01.
  CHECK(f_survival(4.45897, 2, 8) == doctest::Approx(0.05).epsilon(1e-4));
  CHECK(f_survival(8.64911, 2, 8) == doctest::Approx(0.01).epsilon(1e-4));
  CHECK(f_survival(1, 5, 5) == doctest::Approx(0.5).epsilon(1e-12));
  CHECK(f_survival(0, 3, 4) == 1);
}

TEST_CASE("distributions: studentized range quantiles (Tukey's q)") {
  // Check values of analysis-methods.md and standard tables.
  CHECK(qtukey(0.95, 3, 8) == doctest::Approx(4.041).epsilon(2e-4));
  CHECK(qtukey(0.95, 3, 5) == doctest::Approx(4.602).epsilon(2e-4));
  CHECK(qtukey(0.99, 3, 8) == doctest::Approx(5.635).epsilon(3e-4));
  CHECK(qtukey(0.95, 2, 10) == doctest::Approx(3.151).epsilon(3e-4));
  CHECK(qtukey(0.95, 5, 20) == doctest::Approx(4.232).epsilon(3e-4));
  CHECK(qtukey(0.95, 3, 0) == doctest::Approx(3.314).epsilon(3e-4));  // infinite df
  // For two means q / sqrt(2) is Student's t: t(0.975, 10) = 2.228139.
  CHECK(qtukey(0.95, 2, 10) / std::sqrt(2.0) == doctest::Approx(2.228139).epsilon(1e-5));
  CHECK(ptukey(qtukey(0.9, 4, 12), 4, 12) == doctest::Approx(0.9).epsilon(1e-8));
}

TEST_CASE("distributions: MATLAB-style quantiles and binomial log-probabilities") {
  const std::vector<double> v = {5, 1, 4, 2, 3};
  CHECK(quantile_matlab(v, 0.5) == 3);
  CHECK(quantile_matlab(v, 0.25) == doctest::Approx(1.75));  // (i-0.5)/n placement
  CHECK(quantile_matlab(v, 0.05) == 1);                      // clamped
  CHECK(quantile_matlab(v, 0.99) == 5);
  CHECK(quantile_matlab({1, 2, 3, 4}, 0.75) == doctest::Approx(3.5));
  CHECK(std::exp(log_binomial_pmf(2, 5, 0.3)) == doctest::Approx(0.3087));
  CHECK(std::exp(log_binomial_pmf(0, 4, 0.0)) == doctest::Approx(1.0));
  CHECK(std::exp(log_binomial_pmf(3, 3, 1.0)) == doctest::Approx(1.0));
}
