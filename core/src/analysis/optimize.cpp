#include "lfview/analysis/optimize.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace lf::analysis {
namespace {

double dot(const std::vector<double>& a, const std::vector<double>& b) {
  double s = 0;
  for (size_t i = 0; i < a.size(); ++i) s += a[i] * b[i];
  return s;
}

double max_abs(const std::vector<double>& a) {
  double m = 0;
  for (double v : a) m = std::max(m, std::abs(v));
  return m;
}

// The objective along x + t d: value and directional derivative.
struct LineFunction {
  const Objective& f;
  const std::vector<double>& x;
  const std::vector<double>& d;
  std::vector<double> point, grad;
  double operator()(double t, double* slope) {
    point.resize(x.size());
    grad.assign(x.size(), 0.0);
    for (size_t i = 0; i < x.size(); ++i) point[i] = x[i] + t * d[i];
    const double v = f(point, &grad);
    *slope = dot(grad, d);
    return v;
  }
};

// Minimiser of the cubic through (a, fa, da) and (b, fb, db), kept inside
// the interval; bisection when the cubic is of no use.
double cubic_step(double a, double fa, double da, double b, double fb, double db) {
  const double d1 = da + db - 3 * (fa - fb) / (a - b);
  const double disc = d1 * d1 - da * db;
  const double lo = std::min(a, b), hi = std::max(a, b), mid = 0.5 * (a + b);
  if (!(disc >= 0) || !std::isfinite(disc)) return mid;
  const double d2 = std::copysign(std::sqrt(disc), b - a);
  const double t = b - (b - a) * (db + d2 - d1) / (db - da + 2 * d2);
  // Keep away from the ends so that the interval always shrinks.
  const double margin = 0.1 * (hi - lo);
  if (!std::isfinite(t) || t < lo + margin || t > hi - margin) return mid;
  return t;
}

// Strong Wolfe line search (Nocedal & Wright, algorithms 3.5 and 3.6).
// Returns the accepted step, or 0 when none was found. Near the minimum the
// decrease falls below the rounding of f; as in Hager & Zhang's approximate
// Wolfe conditions, a value within rounding of f0 then counts as a
// sufficient decrease and the slope decides.
double wolfe_search(LineFunction& phi, double f0, double g0, double t1, double* f_out) {
  const double c1 = 1e-4, c2 = 0.9;
  const double slack = 1e-13 * std::abs(f0);
  auto too_high = [&](double t, double fv) { return fv > f0 + c1 * t * g0 + slack; };
  double t_prev = 0, f_prev = f0, g_prev = g0, t = t1;
  auto zoom = [&](double lo, double flo, double glo, double hi, double fhi, double ghi) {
    for (int it = 0; it < 30; ++it) {
      const double tj = cubic_step(lo, flo, glo, hi, fhi, ghi);
      double gj;
      const double fj = phi(tj, &gj);
      if (!std::isfinite(fj) || too_high(tj, fj) || fj > flo + slack) {
        hi = tj, fhi = std::isfinite(fj) ? fj : std::numeric_limits<double>::max(),
        ghi = std::isfinite(gj) ? gj : 0;
      } else {
        if (std::abs(gj) <= -c2 * g0) {
          *f_out = fj;
          return tj;
        }
        if (gj * (hi - lo) >= 0) hi = lo, fhi = flo, ghi = glo;
        lo = tj, flo = fj, glo = gj;
      }
      if (std::abs(hi - lo) < 1e-16 * std::max(1.0, std::abs(lo))) break;
    }
    // No Wolfe point: accept lo when it at least decreased the objective.
    if (lo > 0 && flo <= f0 + slack) {
      *f_out = flo;
      return lo;
    }
    return 0.0;
  };
  for (int it = 0; it < 40; ++it) {
    double g;
    const double fv = phi(t, &g);
    if (!std::isfinite(fv) || too_high(t, fv) || (it > 0 && fv > f_prev + slack))
      return zoom(t_prev, f_prev, g_prev, t,
                  std::isfinite(fv) ? fv : std::numeric_limits<double>::max(),
                  std::isfinite(g) ? g : 0);
    if (std::abs(g) <= -c2 * g0) {
      *f_out = fv;
      return t;
    }
    if (g >= 0) return zoom(t, fv, g, t_prev, f_prev, g_prev);
    t_prev = t, f_prev = fv, g_prev = g;
    t *= 2;
  }
  return 0.0;
}

}  // namespace

MinimizeResult minimize_bfgs(const Objective& f, std::vector<double> x,
                             const MinimizeOptions& opt) {
  const size_t n = x.size();
  MinimizeResult r;
  std::vector<double> g(n, 0.0);
  double fx = f(x, &g);
  // Inverse Hessian approximation, row-major n x n; identity at first and
  // rescaled after the first step.
  std::vector<double> H(n * n, 0.0);
  for (size_t i = 0; i < n; ++i) H[i * n + i] = 1;
  bool scaled = false;
  std::vector<double> d(n), s(n), y(n), Hy(n);
  r.message = "iteration limit";
  int it = 0;
  for (; it < opt.max_iterations; ++it) {
    if (!std::isfinite(fx)) {
      r.message = "objective not finite";
      break;
    }
    if (max_abs(g) <= opt.gradient_tolerance) {
      r.message = "gradient below tolerance";
      break;
    }
    for (size_t i = 0; i < n; ++i) {
      double v = 0;
      for (size_t j = 0; j < n; ++j) v -= H[i * n + j] * g[j];
      d[i] = v;
    }
    double slope = dot(g, d);
    if (!(slope < 0)) {  // lost descent (rounding): restart from steepest descent
      for (size_t i = 0; i < n; ++i) d[i] = -g[i];
      std::fill(H.begin(), H.end(), 0.0);
      for (size_t i = 0; i < n; ++i) H[i * n + i] = 1;
      scaled = false;
      slope = dot(g, d);
    }
    const double t0 = scaled ? 1.0 : std::min(1.0, 1.0 / std::max(1e-300, max_abs(g)));
    LineFunction phi{f, x, d, {}, {}};
    double f_new = fx;
    const double t = wolfe_search(phi, fx, slope, t0, &f_new);
    if (t == 0) {
      r.message = "line search found no decrease";
      break;
    }
    std::vector<double> x_new(n), g_new(n, 0.0);
    for (size_t i = 0; i < n; ++i) x_new[i] = x[i] + t * d[i];
    f_new = f(x_new, &g_new);
    for (size_t i = 0; i < n; ++i) s[i] = x_new[i] - x[i], y[i] = g_new[i] - g[i];
    const double step = max_abs(s) / std::max(1.0, max_abs(x_new));
    const double sy = dot(s, y);
    x.swap(x_new), g.swap(g_new);
    const double f_old = fx;
    fx = f_new;
    if (sy > 1e-12 * std::sqrt(dot(s, s) * dot(y, y))) {
      if (!scaled) {
        const double gamma = sy / dot(y, y);
        for (double& h : H) h *= gamma;
        scaled = true;
      }
      // H <- (I - rho s y^T) H (I - rho y s^T) + rho s s^T
      const double rho = 1 / sy;
      for (size_t i = 0; i < n; ++i) {
        double v = 0;
        for (size_t j = 0; j < n; ++j) v += H[i * n + j] * y[j];
        Hy[i] = v;
      }
      const double yHy = dot(y, Hy);
      for (size_t i = 0; i < n; ++i)
        for (size_t j = 0; j < n; ++j)
          H[i * n + j] +=
              -rho * (Hy[i] * s[j] + s[i] * Hy[j]) + (rho * rho * yHy + rho) * s[i] * s[j];
    }
    if (step < opt.step_tolerance && std::abs(f_old - fx) <= 1e-16 * std::abs(fx)) {
      r.message = "step below tolerance";
      ++it;
      break;
    }
  }
  r.iterations = it;
  r.x = std::move(x);
  r.value = fx;
  r.gradient_norm = max_abs(g);
  r.converged = std::isfinite(fx) && r.gradient_norm <= opt.gradient_tolerance;
  return r;
}

std::vector<double> numeric_gradient(const Objective& f, const std::vector<double>& x, double h) {
  std::vector<double> g(x.size()), p = x;
  for (size_t i = 0; i < x.size(); ++i) {
    p[i] = x[i] + h;
    const double fp = f(p, nullptr);
    p[i] = x[i] - h;
    const double fm = f(p, nullptr);
    p[i] = x[i];
    g[i] = (fp - fm) / (2 * h);
  }
  return g;
}

}  // namespace lf::analysis
