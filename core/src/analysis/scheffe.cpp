#include "lfview/analysis/scheffe.hpp"

#include <cmath>
#include <limits>

#include "lfview/analysis/distributions.hpp"
#include "lfview/util/error.hpp"

namespace lf::analysis {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// x[l][i][j] with a flag for presence.
struct Cube {
  int t, n;
  std::vector<double> x;
  std::vector<int> seen;
  Cube(int t_, int n_)
      : t(t_), n(n_), x(static_cast<size_t>(t_) * t_ * n_, 0.0), seen(x.size(), 0) {}
  size_t at(int l, int i, int j) const { return (static_cast<size_t>(l) * t + i) * t + j; }
};

Cube fill(int t, int n, const std::vector<GradedComparison>& data, bool ordered) {
  if (t < 2) throw InputError("Scheffe: need at least 2 stimuli (got " + std::to_string(t) + ")");
  if (n < 1) throw InputError("Scheffe: need at least 1 subject");
  Cube c(t, n);
  for (const auto& g : data) {
    if (g.subject < 0 || g.subject >= n || g.first < 0 || g.first >= t || g.second < 0 ||
        g.second >= t || g.first == g.second || !std::isfinite(g.score))
      throw InputError("Scheffe: judgement out of range (subject " + std::to_string(g.subject) +
                       ", pair " + std::to_string(g.first) + "-" + std::to_string(g.second) + ")");
    int i = g.first, j = g.second;
    double s = g.score;
    if (!ordered && i > j) std::swap(i, j), s = -s;
    const size_t k = c.at(g.subject, i, j);
    if (c.seen[k]++)
      throw InputError("Scheffe: subject " + std::to_string(g.subject) + " judged pair " +
                       std::to_string(g.first) + "-" + std::to_string(g.second) +
                       " more than once");
    c.x[k] = s;
  }
  for (int l = 0; l < n; ++l)
    for (int i = 0; i < t; ++i)
      for (int j = 0; j < t; ++j)
        if (i != j && (ordered || i < j) && !c.seen[c.at(l, i, j)])
          throw InputError("Scheffe: subject " + std::to_string(l) + " did not judge pair " +
                           std::to_string(i) + "-" + std::to_string(j) +
                           (ordered ? " in this order" : ""));
  return c;
}

ScheffeTerm make_term(const std::string& name, double ss, int df) {
  ScheffeTerm t;
  t.name = name, t.ss = ss, t.df = df;
  t.ms = df > 0 ? ss / df : kNaN;
  t.f = kNaN, t.p = kNaN;
  return t;
}

const ScheffeTerm* find_term(const std::vector<ScheffeTerm>& terms, const std::string& name) {
  for (const auto& t : terms)
    if (t.name == name) return &t;
  return nullptr;
}

// F tests of every effect against the error term, and the yardsticks. With
// no error degrees of freedom (two stimuli: the model is saturated) the
// main and order effects are tested against their interaction with the
// subjects instead, as for random subjects (for two stimuli this is the
// paired t-test of the preferences).
void finish(ScheffeResult& r, double yard_divisor) {
  const ScheffeTerm& err = *find_term(r.terms, "error");
  r.error_ms = err.ms;
  r.error_df = err.df;
  auto test = [&](ScheffeTerm& t, const ScheffeTerm& against) {
    if (t.df <= 0 || against.df <= 0 || !(against.ms > 0)) return;
    t.f = t.ms / against.ms;
    t.p = f_survival(t.f, t.df, against.df);
  };
  const ScheffeTerm* yard_term = nullptr;
  if (err.df > 0 && err.ms > 0) {
    r.tested_against = "error";
    for (auto& t : r.terms)
      if (t.name != "error" && t.name != "total") test(t, err);
    yard_term = &err;
  } else {
    r.tested_against = "subject interactions";
    const ScheffeTerm* main_b = find_term(r.terms, "main x subject");
    const ScheffeTerm* order_b = find_term(r.terms, "order x subject");
    for (auto& t : r.terms) {
      if (t.name == "main effect" && main_b) test(t, *main_b);
      if (t.name == "order effect" && order_b) test(t, *order_b);
    }
    if (main_b && main_b->df > 0 && main_b->ms > 0) yard_term = main_b;
  }
  if (yard_term) {
    const double se = std::sqrt(yard_term->ms / yard_divisor);
    r.yardstick_05 = qtukey(0.95, r.stimuli, yard_term->df) * se;
    r.yardstick_01 = qtukey(0.99, r.stimuli, yard_term->df) * se;
  } else {
    r.tested_against = "nothing";
    r.yardstick_05 = r.yardstick_01 = kNaN;
  }
}

}  // namespace

const ScheffeTerm& ScheffeResult::term(const std::string& name) const {
  for (const auto& t : terms)
    if (t.name == name) return t;
  throw InputError("Scheffe: no term '" + name + "'");
}

bool ScheffeResult::differs(int i, int j, double level) const {
  const double y = level <= 0.01 ? yardstick_01 : yardstick_05;
  return std::isfinite(y) && std::abs(main_effects[i] - main_effects[j]) > y;
}

ScheffeResult scheffe_ura(int t, int n, const std::vector<GradedComparison>& data) {
  const Cube c = fill(t, n, data, true);
  // Marginal sums: X_ij. (over subjects), X_i.l and X_.il (rows and columns
  // per subject), X_..l and X_...
  std::vector<double> xij(static_cast<size_t>(t) * t, 0.0), xil(static_cast<size_t>(t) * n, 0.0),
      xjil(static_cast<size_t>(t) * n, 0.0), xl(n, 0.0);
  double total = 0, st = 0;
  for (int l = 0; l < n; ++l)
    for (int i = 0; i < t; ++i)
      for (int j = 0; j < t; ++j) {
        if (i == j) continue;
        const double v = c.x[c.at(l, i, j)];
        xij[i * t + j] += v;
        xil[i * n + l] += v;
        xjil[j * n + l] += v;
        xl[l] += v;
        total += v;
        st += v * v;
      }
  ScheffeResult r;
  r.variation = ScheffeVariation::Ura;
  r.stimuli = t, r.subjects = n;
  r.main_effects.assign(t, 0.0);
  double s_alpha = 0;
  for (int i = 0; i < t; ++i) {
    double row = 0, col = 0;
    for (int j = 0; j < t; ++j) row += xij[i * t + j], col += xij[j * t + i];
    r.main_effects[i] = (row - col) / (2.0 * t * n);
    s_alpha += (row - col) * (row - col) / (2.0 * t * n);
  }
  double s_alpha_b = 0;
  for (int i = 0; i < t; ++i)
    for (int l = 0; l < n; ++l) {
      const double d = xil[i * n + l] - xjil[i * n + l];
      s_alpha_b += d * d / (2.0 * t);
    }
  s_alpha_b -= s_alpha;
  double s_gamma = 0;
  for (int i = 0; i < t; ++i)
    for (int j = i + 1; j < t; ++j) {
      const double d = xij[i * t + j] - xij[j * t + i];
      s_gamma += d * d / (2.0 * n);
    }
  s_gamma -= s_alpha;
  const double pairs = static_cast<double>(t) * (t - 1);
  const double s_delta = total * total / (pairs * n);
  r.order_effect = total / (pairs * n);
  double s_delta_b = 0;
  r.subject_order.resize(n);
  for (int l = 0; l < n; ++l) {
    s_delta_b += xl[l] * xl[l] / pairs;
    r.subject_order[l] = xl[l] / pairs - r.order_effect;
  }
  s_delta_b -= s_delta;
  const int df_total = t * (t - 1) * n, df_a = t - 1, df_ab = (t - 1) * (n - 1),
            df_g = (t - 1) * (t - 2) / 2, df_d = 1, df_db = n - 1;
  const int df_e = df_total - df_a - df_ab - df_g - df_d - df_db;
  const double s_e = st - (s_alpha + s_alpha_b + s_gamma + s_delta + s_delta_b);
  r.terms = {make_term("main effect", s_alpha, df_a),
             make_term("main x subject", s_alpha_b, df_ab),
             make_term("combination", s_gamma, df_g),
             make_term("order effect", s_delta, df_d),
             make_term("order x subject", s_delta_b, df_db),
             make_term("error", s_e, df_e),
             make_term("total", st, df_total)};
  finish(r, 2.0 * t * n);
  return r;
}

ScheffeResult scheffe_nakaya(int t, int n, const std::vector<GradedComparison>& data) {
  const Cube c = fill(t, n, data, false);
  // x_ij. for i < j; x_ji = -x_ij by construction.
  std::vector<double> xij(static_cast<size_t>(t) * t, 0.0), xil(static_cast<size_t>(t) * n, 0.0);
  double st = 0;
  for (int l = 0; l < n; ++l)
    for (int i = 0; i < t; ++i)
      for (int j = i + 1; j < t; ++j) {
        const double v = c.x[c.at(l, i, j)];
        xij[i * t + j] += v, xij[j * t + i] -= v;
        xil[i * n + l] += v, xil[j * n + l] -= v;
        st += v * v;
      }
  ScheffeResult r;
  r.variation = ScheffeVariation::Nakaya;
  r.stimuli = t, r.subjects = n;
  r.main_effects.assign(t, 0.0);
  double s_alpha = 0;
  for (int i = 0; i < t; ++i) {
    double row = 0;
    for (int j = 0; j < t; ++j) row += xij[i * t + j];
    r.main_effects[i] = row / (static_cast<double>(t) * n);
    s_alpha += row * row / (static_cast<double>(t) * n);
  }
  double s_alpha_b = 0;
  for (int i = 0; i < t; ++i)
    for (int l = 0; l < n; ++l) s_alpha_b += xil[i * n + l] * xil[i * n + l] / t;
  s_alpha_b -= s_alpha;
  double s_gamma = 0;
  for (int i = 0; i < t; ++i)
    for (int j = i + 1; j < t; ++j) s_gamma += xij[i * t + j] * xij[i * t + j] / n;
  s_gamma -= s_alpha;
  const int df_total = t * (t - 1) / 2 * n, df_a = t - 1, df_ab = (t - 1) * (n - 1),
            df_g = (t - 1) * (t - 2) / 2;
  const int df_e = df_total - df_a - df_ab - df_g;
  const double s_e = st - s_alpha - s_alpha_b - s_gamma;
  r.terms = {make_term("main effect", s_alpha, df_a), make_term("main x subject", s_alpha_b, df_ab),
             make_term("combination", s_gamma, df_g), make_term("error", s_e, df_e),
             make_term("total", st, df_total)};
  finish(r, static_cast<double>(t) * n);
  return r;
}

}  // namespace lf::analysis
