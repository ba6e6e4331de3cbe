#include "lfview/analysis/distributions.hpp"

#include <algorithm>
#include <array>
#include <boost/math/distributions/fisher_f.hpp>
#include <boost/math/distributions/normal.hpp>
#include <boost/math/quadrature/gauss.hpp>
#include <boost/math/special_functions/beta.hpp>
#include <cmath>
#include <limits>
#include <map>
#include <mutex>
#include <numbers>
#include <stdexcept>
#include <tuple>
#include <vector>

namespace lf::analysis {
namespace {

// In double, not promoted to long double (Boost's default): the studentized
// range integrates Phi some 200 000 times per probability, and long double's
// erf made qtukey most of analyze's run time; double's erf is within an ulp
// or two.
using DoublePolicy = boost::math::policies::policy<boost::math::policies::promote_double<false>>;
const boost::math::normal_distribution<double, DoublePolicy> kStandardNormal(0.0, 1.0);

// 16-point Gauss-Legendre rule on [-1, 1] from Boost.Math (its tables hold the
// non-negative nodes; an even order has no node at 0).
using Gauss16 = boost::math::quadrature::gauss<double, 16>;
struct GaussLegendre {
  std::vector<double> x, w;
  GaussLegendre() {
    for (size_t i = 0; i < Gauss16::abscissa().size(); ++i)
      for (double sign : {-1.0, 1.0}) {
        x.push_back(sign * Gauss16::abscissa()[i]);
        w.push_back(Gauss16::weights()[i]);
      }
  }
};
const GaussLegendre& gauss_legendre() {
  static const GaussLegendre gl;
  return gl;
}

// Composite Gauss-Legendre integral of f over [a, b] in `panels` pieces.
template <class F>
double integrate(F&& f, double a, double b, int panels) {
  const double h = (b - a) / panels;
  double sum = 0;
  for (int p = 0; p < panels; ++p) sum += Gauss16::integrate(f, a + p * h, a + (p + 1) * h);
  return sum;
}

// Nodes of the integral over the smallest of the k normals, with phi and
// Phi there (computed once: only Phi(z + w) depends on the range w).
struct RangeNodes {
  std::vector<double> z, weight_pdf, cdf;
  RangeNodes() {
    const GaussLegendre& gl = gauss_legendre();
    const int panels = 24;
    const double a = -8.5, b = 8.5, h = (b - a) / panels;
    for (int p = 0; p < panels; ++p)
      for (size_t i = 0; i < gl.x.size(); ++i) {
        const double x = a + (p + 0.5) * h + 0.5 * h * gl.x[i];
        z.push_back(x);
        weight_pdf.push_back(0.5 * h * gl.w[i] * normal_pdf(x));
        cdf.push_back(normal_cdf(x));
      }
  }
};

double int_power(double x, int n) {
  double r = 1;
  for (; n > 0; --n) r *= x;
  return r;
}

// P(range of k standard normals < w) = k * integral of phi(z) (Phi(z + w) - Phi(z))^(k-1).
double range_cdf(double w, int k) {
  if (w <= 0) return 0;
  static const RangeNodes nodes;
  double v = 0;
  for (size_t i = 0; i < nodes.z.size(); ++i) {
    const double d = std::max(0.0, normal_cdf(nodes.z[i] + w) - nodes.cdf[i]);
    v += nodes.weight_pdf[i] * (k <= 64 ? int_power(d, k - 1) : std::pow(d, k - 1));
  }
  return std::min(1.0, k * v);
}

}  // namespace

double normal_pdf(double x) {
  return boost::math::pdf(kStandardNormal, x);
}

double normal_cdf(double x) {
  return boost::math::cdf(kStandardNormal, x);
}

double log_normal_cdf(double x) {
  if (x > -30) return std::log(normal_cdf(x));
  // Asymptotic series of the Mills ratio; relative error < 1e-12 here.
  const double x2 = x * x;
  const double x4 = x2 * x2;
  const double series = 1 - 1 / x2 + 3 / x4 - 15 / (x4 * x2) + 105 / (x4 * x4);
  return -0.5 * x2 - std::log(-x) - 0.5 * std::log(2 * std::numbers::pi) + std::log(series);
}

double inverse_mills(double x) {
  if (x > -30) return normal_pdf(x) / normal_cdf(x);
  const double x2 = x * x;
  const double x4 = x2 * x2;
  return -x / (1 - 1 / x2 + 3 / x4 - 15 / (x4 * x2) + 105 / (x4 * x4));
}

double normal_quantile(double p) {
  if (!(p > 0 && p < 1)) {
    if (p == 0) return -std::numeric_limits<double>::infinity();
    if (p == 1) return std::numeric_limits<double>::infinity();
    return std::numeric_limits<double>::quiet_NaN();
  }
  return boost::math::quantile(kStandardNormal, p);
}

double regularized_beta(double a, double b, double x) {
  if (!(a > 0 && b > 0) || !(x >= 0 && x <= 1))
    throw std::domain_error("regularized_beta: bad argument");
  return boost::math::ibeta(a, b, x);
}

double f_survival(double f, double d1, double d2) {
  if (!(f > 0)) return 1;
  if (!std::isfinite(f)) return 0;
  return boost::math::cdf(
      boost::math::complement(boost::math::fisher_f_distribution<double>(d1, d2), f));
}

double ptukey(double q, int k, double df) {
  if (k < 2) throw std::domain_error("ptukey: need at least 2 means");
  if (!(q > 0)) return 0;
  if (df <= 0 || df > 25000) return range_cdf(q, k);
  // Average the range distribution over s = sqrt(chi2_df / df).
  const double half = 0.5 * df;
  const double log_norm = half * std::log(df) - std::lgamma(half) - (half - 1) * std::log(2.0);
  const double spread = 1 / std::sqrt(2 * df);
  const double lo = std::max(0.0, 1 - 14 * spread), hi = 1 + 14 * spread;
  const double v = integrate(
      [&](double s) {
        if (s <= 0) return 0.0;
        const double log_g = log_norm + (df - 1) * std::log(s) - half * s * s;
        return std::exp(log_g) * range_cdf(q * s, k);
      },
      lo, hi, 32);
  return std::min(1.0, std::max(0.0, v));
}

namespace {
double qtukey_uncached(double p, int k, double df);
}

double qtukey(double p, int k, double df) {
  if (!(p > 0 && p < 1)) throw std::domain_error("qtukey: p must be in (0, 1)");
  // Reports ask for the same few (p, k, df) many times.
  static std::mutex mutex;
  static std::map<std::tuple<double, int, double>, double> cache;
  const auto key = std::make_tuple(p, k, df);
  {
    std::lock_guard<std::mutex> lock(mutex);
    const auto it = cache.find(key);
    if (it != cache.end()) return it->second;
  }
  const double q = qtukey_uncached(p, k, df);
  std::lock_guard<std::mutex> lock(mutex);
  return cache[key] = q;
}

namespace {
double qtukey_uncached(double p, int k, double df) {
  double lo = 0, hi = 2, flo = -p, fhi = ptukey(hi, k, df) - p;
  while (fhi < 0) {
    lo = hi, flo = fhi;
    hi *= 2;
    fhi = ptukey(hi, k, df) - p;
    if (hi > 1e6) throw std::domain_error("qtukey: no bracket");
  }
  // Illinois regula falsi: superlinear, always bracketed.
  int side = 0;
  for (int it = 0; it < 100 && hi - lo > 1e-11 * hi; ++it) {
    const double x = (lo * fhi - hi * flo) / (fhi - flo);
    const double fx = ptukey(x, k, df) - p;
    if (fx == 0) return x;
    if ((fx < 0) == (flo < 0)) {
      lo = x, flo = fx;
      if (side == -1) fhi *= 0.5;
      side = -1;
    } else {
      hi = x, fhi = fx;
      if (side == 1) flo *= 0.5;
      side = 1;
    }
  }
  return 0.5 * (lo + hi);
}
}  // namespace

double quantile_matlab(std::vector<double> v, double p) {
  if (v.empty()) return std::numeric_limits<double>::quiet_NaN();
  std::sort(v.begin(), v.end());
  const double n = static_cast<double>(v.size());
  const double pos = p * n - 0.5;  // 0-based position of probability p
  if (pos <= 0) return v.front();
  if (pos >= n - 1) return v.back();
  const size_t i = static_cast<size_t>(std::floor(pos));
  const double t = pos - static_cast<double>(i);
  return v[i] + t * (v[i + 1] - v[i]);
}

double log_binomial_pmf(double k, double n, double p) {
  const double log_choose = std::lgamma(n + 1) - std::lgamma(k + 1) - std::lgamma(n - k + 1);
  const double a = k > 0 ? k * std::log(p) : 0.0;
  const double b = n - k > 0 ? (n - k) * std::log1p(-p) : 0.0;
  return log_choose + a + b;
}

}  // namespace lf::analysis
