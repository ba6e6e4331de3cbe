#include "lfview/analysis/distributions.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <map>
#include <mutex>
#include <stdexcept>
#include <tuple>

namespace lf::analysis {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kInvSqrt2Pi = 0.39894228040143267794;

// Gauss-Legendre nodes and weights on [-1, 1], found by Newton's method on
// the Legendre polynomial (computed once).
struct GaussLegendre {
  static constexpr int kOrder = 16;
  std::array<double, kOrder> x{}, w{};
  GaussLegendre() {
    const int n = kOrder;
    for (int i = 0; i < (n + 1) / 2; ++i) {
      double z = std::cos(kPi * (i + 0.75) / (n + 0.5)), dp = 0;
      for (int it = 0; it < 100; ++it) {
        double p0 = 1, p1 = 0;
        for (int j = 1; j <= n; ++j) {
          const double p2 = p1;
          p1 = p0;
          p0 = ((2.0 * j - 1) * z * p1 - (j - 1.0) * p2) / j;
        }
        dp = n * (z * p0 - p1) / (z * z - 1);
        const double dz = p0 / dp;
        z -= dz;
        if (std::abs(dz) < 1e-16) break;
      }
      x[i] = -z, x[n - 1 - i] = z;
      w[i] = w[n - 1 - i] = 2 / ((1 - z * z) * dp * dp);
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
  const GaussLegendre& gl = gauss_legendre();
  const double h = (b - a) / panels;
  double sum = 0;
  for (int p = 0; p < panels; ++p) {
    const double mid = a + (p + 0.5) * h;
    for (int i = 0; i < GaussLegendre::kOrder; ++i) sum += gl.w[i] * f(mid + 0.5 * h * gl.x[i]);
  }
  return sum * 0.5 * h;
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
      for (int i = 0; i < GaussLegendre::kOrder; ++i) {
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
  return kInvSqrt2Pi * std::exp(-0.5 * x * x);
}

double normal_cdf(double x) {
  return 0.5 * std::erfc(-x / std::sqrt(2.0));
}

double log_normal_cdf(double x) {
  if (x > -30) return std::log(normal_cdf(x));
  // Asymptotic series of the Mills ratio; relative error < 1e-12 here.
  const double x2 = x * x;
  const double x4 = x2 * x2;
  const double series = 1 - 1 / x2 + 3 / x4 - 15 / (x4 * x2) + 105 / (x4 * x4);
  return -0.5 * x2 - std::log(-x) - 0.5 * std::log(2 * kPi) + std::log(series);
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
  // Acklam's rational approximation (relative error 1.2e-9), then Halley
  // steps on Phi for full precision.
  static const double a[] = {-3.969683028665376e+01, 2.209460984245205e+02,  -2.759285104469687e+02,
                             1.383577518672690e+02,  -3.066479806614716e+01, 2.506628277459239e+00};
  static const double b[] = {-5.447609879822406e+01, 1.615858368580409e+02, -1.556989798598866e+02,
                             6.680131188771972e+01, -1.328068155288572e+01};
  static const double c[] = {-7.784894002430293e-03, -3.223964580411365e-01, -2.400758277161838e+00,
                             -2.549732539343734e+00, 4.374664141464968e+00,  2.938163982698783e+00};
  static const double d[] = {7.784695709041462e-03, 3.224671290700398e-01, 2.445134137142996e+00,
                             3.754408661907416e+00};
  const double plow = 0.02425;
  double x;
  if (p < plow) {
    const double q = std::sqrt(-2 * std::log(p));
    x = (((((c[0] * q + c[1]) * q + c[2]) * q + c[3]) * q + c[4]) * q + c[5]) /
        ((((d[0] * q + d[1]) * q + d[2]) * q + d[3]) * q + 1);
  } else if (p <= 1 - plow) {
    const double q = p - 0.5, r = q * q;
    x = (((((a[0] * r + a[1]) * r + a[2]) * r + a[3]) * r + a[4]) * r + a[5]) * q /
        (((((b[0] * r + b[1]) * r + b[2]) * r + b[3]) * r + b[4]) * r + 1);
  } else {
    const double q = std::sqrt(-2 * std::log1p(-p));
    x = -(((((c[0] * q + c[1]) * q + c[2]) * q + c[3]) * q + c[4]) * q + c[5]) /
        ((((d[0] * q + d[1]) * q + d[2]) * q + d[3]) * q + 1);
  }
  for (int it = 0; it < 2; ++it) {
    // Work on the tail that is small, so that the residual keeps its digits.
    const double e = x < 0 ? normal_cdf(x) - p : (1 - p) - normal_cdf(-x);
    const double u = e * std::sqrt(2 * kPi) * std::exp(0.5 * x * x);
    x -= u / (1 + 0.5 * x * u);
  }
  return x;
}

double regularized_beta(double a, double b, double x) {
  if (!(a > 0 && b > 0) || !(x >= 0 && x <= 1))
    throw std::domain_error("regularized_beta: bad argument");
  if (x == 0 || x == 1) return x;
  if (x > (a + 1) / (a + b + 2)) return 1 - regularized_beta(b, a, 1 - x);
  // Continued fraction by the modified Lentz method.
  const double tiny = 1e-300;
  double c = 1, d = 1 - (a + b) * x / (a + 1);
  if (std::abs(d) < tiny) d = tiny;
  d = 1 / d;
  double h = d;
  for (int m = 1; m <= 1000; ++m) {
    const int m2 = 2 * m;
    double aa = m * (b - m) * x / ((a - 1 + m2) * (a + m2));
    d = 1 + aa * d;
    if (std::abs(d) < tiny) d = tiny;
    c = 1 + aa / c;
    if (std::abs(c) < tiny) c = tiny;
    d = 1 / d;
    h *= d * c;
    aa = -(a + m) * (a + b + m) * x / ((a + m2) * (a + 1 + m2));
    d = 1 + aa * d;
    if (std::abs(d) < tiny) d = tiny;
    c = 1 + aa / c;
    if (std::abs(c) < tiny) c = tiny;
    d = 1 / d;
    const double del = d * c;
    h *= del;
    if (std::abs(del - 1) < 1e-16) break;
  }
  const double front = std::exp(std::lgamma(a + b) - std::lgamma(a) - std::lgamma(b) +
                                a * std::log(x) + b * std::log1p(-x));
  return front * h / a;
}

double f_survival(double f, double d1, double d2) {
  if (!(f > 0)) return 1;
  if (!std::isfinite(f)) return 0;
  return regularized_beta(0.5 * d2, 0.5 * d1, d2 / (d2 + d1 * f));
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
