#pragma once
// Probability distributions the paired-comparison statistics need: the
// normal (CDF, log-CDF, quantile, inverse Mills ratio), Student's F through
// the regularised incomplete beta, the studentized range (Tukey's q, for
// Scheffé's yardstick) and MATLAB-style sample quantiles (pwcmp's CIs and
// outlier quartiles). All in double precision; the normal, beta and F
// functions and the quadrature are Boost.Math's (libboost-math-dev), the
// studentized range (which Boost lacks) is integrated here with its rules.
#include <vector>

namespace lf::analysis {

double normal_pdf(double x);
double normal_cdf(double x);      // Phi(x)
double log_normal_cdf(double x);  // log Phi(x), accurate far into the left tail
// phi(x) / Phi(x), the inverse Mills ratio, accurate for very negative x.
double inverse_mills(double x);
// Phi^-1(p) for 0 < p < 1, to full double precision.
double normal_quantile(double p);

// Regularised incomplete beta I_x(a, b), a, b > 0, 0 <= x <= 1.
double regularized_beta(double a, double b, double x);
// Upper tail P(F > f) of Fisher's F with (d1, d2) degrees of freedom.
double f_survival(double f, double d1, double d2);

// Studentized range: P(Q <= q) for k means and df error degrees of freedom
// (df <= 0 means infinite), and its quantile (R's ptukey / qtukey).
double ptukey(double q, int k, double df);
double qtukey(double p, int k, double df);

// MATLAB's quantile/prctile: sorted values placed at probabilities
// (i - 0.5) / n, linear interpolation between, clamped at the ends.
double quantile_matlab(std::vector<double> values, double p);

// log of the binomial probability of k successes in n trials with success
// probability p; k and n may be fractional (ties counted as halves).
double log_binomial_pmf(double k, double n, double p);

}  // namespace lf::analysis
