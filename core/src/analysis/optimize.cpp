#include "lfview/analysis/optimize.hpp"

#include <nlopt.h>

#include <algorithm>
#include <cmath>
#include <exception>
#include <limits>
#include <memory>

namespace lf::analysis {
namespace {

double max_abs(const double* v, size_t n) {
  double m = 0;
  for (size_t i = 0; i < n; ++i) m = std::max(m, std::abs(v[i]));
  return m;
}

// What the C callback needs; exceptions are kept here and rethrown after
// nlopt_optimize returns (they must not unwind through the C library).
struct Callback {
  const Objective& f;
  double tolerance;
  nlopt_opt opt;
  std::vector<double> x, grad;
  int evaluations = 0;
  bool reached_tolerance = false;
  std::vector<double> best_x;  // the point that met the tolerance
  std::exception_ptr error;
};

double evaluate(unsigned n, const double* x, double* grad, void* data) {
  auto& c = *static_cast<Callback*>(data);
  ++c.evaluations;
  try {
    c.x.assign(x, x + n);
    c.grad.assign(n, 0.0);
    const double v = c.f(c.x, grad ? &c.grad : nullptr);
    if (grad) std::copy(c.grad.begin(), c.grad.end(), grad);
    // A non-finite value is "too high": the line search steps back.
    if (!std::isfinite(v)) return std::numeric_limits<double>::max();
    if (grad && max_abs(grad, n) <= c.tolerance) {
      c.reached_tolerance = true;
      c.best_x = c.x;
      nlopt_force_stop(c.opt);
    }
    return v;
  } catch (...) {
    c.error = std::current_exception();
    nlopt_force_stop(c.opt);
    return std::numeric_limits<double>::max();
  }
}

const char* describe(nlopt_result r) {
  switch (r) {
    case NLOPT_SUCCESS:
      return "gradient below the library's tolerance";
    case NLOPT_FTOL_REACHED:
      return "objective stopped changing (rounding)";
    case NLOPT_XTOL_REACHED:
      return "step stopped changing x (rounding)";
    case NLOPT_MAXEVAL_REACHED:
      return "evaluation limit";
    case NLOPT_OUT_OF_MEMORY:
      return "out of memory";
    default:
      return "minimiser failed";
  }
}

}  // namespace

MinimizeResult minimize(const Objective& f, std::vector<double> x, const MinimizeOptions& opt) {
  const unsigned n = static_cast<unsigned>(x.size());
  MinimizeResult r;
  std::unique_ptr<nlopt_opt_s, decltype(&nlopt_destroy)> handle(nlopt_create(NLOPT_LD_LBFGS, n),
                                                                &nlopt_destroy);
  if (!handle) throw std::bad_alloc();
  nlopt_opt o = handle.get();
  // Below the library's own tolerance the library stops first.
  const double tolerance = std::max(opt.gradient_tolerance, kLibraryGradientTolerance);
  Callback cb{f, tolerance, o, {}, {}, 0, false, {}, {}};
  nlopt_set_min_objective(o, evaluate, &cb);
  // No value or step tolerance of ours: only the gradient, the library's
  // own 1e-8 and the rounding floor stop it.
  nlopt_set_ftol_rel(o, 0.0);
  nlopt_set_xtol_rel(o, 0.0);
  nlopt_set_maxeval(o, opt.max_evaluations);
  // Full memory for the small problems here (a few dozen conditions).
  nlopt_set_vector_storage(o, std::max(n, 10u));
  double value = 0;
  const nlopt_result rc = nlopt_optimize(o, x.data(), &value);
  if (cb.error) std::rethrow_exception(cb.error);
  if (cb.reached_tolerance) x = cb.best_x;
  r.evaluations = cb.evaluations;
  r.message = cb.reached_tolerance ? "gradient below tolerance" : describe(rc);
  // The gradient at the returned point (NLopt does not report it).
  std::vector<double> g(n, 0.0);
  r.value = f(x, &g);
  r.gradient_norm = max_abs(g.data(), n);
  bool finite = std::isfinite(r.value);
  for (double v : x) finite = finite && std::isfinite(v);
  r.converged = finite && (r.gradient_norm <= tolerance || rc == NLOPT_SUCCESS ||
                           rc == NLOPT_FTOL_REACHED || rc == NLOPT_XTOL_REACHED);
  r.x = std::move(x);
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
