// Observer screening (docs/analysis.md, "Screening"): XY/YX sign consistency,
// agreement within one scale step, the coefficient of consistence from
// circular triads, pwcmp's dist_L and response times against the panel's.
#include <algorithm>
#include <cmath>
#include <limits>
#include <map>

#include "lfview/analysis/analysis.hpp"

namespace lf::analysis {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

int sign(int v) {
  return (v > 0) - (v < 0);
}

double median(std::vector<double> v) {
  if (v.empty()) return kNaN;
  std::sort(v.begin(), v.end());
  const size_t n = v.size();
  return n % 2 ? v[n / 2] : (v[n / 2 - 1] + v[n / 2]) / 2;
}

}  // namespace

std::optional<TriadCount> circular_triads(const ComparisonMatrix& m) {
  const int t = m.n;
  if (t < 3) return std::nullopt;
  double sum_sq = 0;
  for (int i = 0; i < t; ++i) {
    double a = 0;  // i's score in the tournament: 1 per pair it won, 1/2 per tie
    for (int j = 0; j < t; ++j) {
      if (i == j) continue;
      if (!(m(i, j) + m(j, i) > 0))
        return std::nullopt;  // a pair not judged: no complete tournament
      a += m(i, j) > m(j, i) ? 1.0 : m(i, j) == m(j, i) ? 0.5 : 0.0;
    }
    sum_sq += a * a;
  }
  TriadCount c;
  c.conditions = t;
  c.triads = t * (t - 1) * (2.0 * t - 1) / 12 - sum_sq / 2;
  const double max_triads =
      t % 2 ? (double(t) * t * t - t) / 24 : (double(t) * t * t - 4.0 * t) / 24;
  c.consistence = std::clamp(1 - c.triads / max_triads, 0.0, 1.0);
  return c;
}

std::vector<ParticipantScreening> screen_participants(const Dataset& d,
                                                      const std::vector<Unit>& units,
                                                      const OutlierResult& outliers,
                                                      const AnalysisOptions& opt) {
  const size_t n = d.participants.size();
  std::vector<ParticipantScreening> out(n);
  std::map<std::pair<int, int>, std::map<int, int>>
      orders;  // (participant, pair) -> order -> normalised
  std::vector<std::vector<double>> rts(n);
  for (const Judgement& j : d.judgements) {
    orders[{j.participant, j.pair}][static_cast<int>(j.order)] = j.normalized;
    ++out[j.participant].votes;
    rts[j.participant].push_back(static_cast<double>(j.rt_ms));
  }
  for (const auto& [key, o] : orders) {
    if (o.size() != 2) continue;
    ParticipantScreening& s = out[key.first];
    const int xy = o.begin()->second, yx = o.rbegin()->second;
    ++s.both_orders;
    s.consistent += sign(xy) == sign(yx);
    s.agreeing += std::abs(xy - yx) <= 1;
  }
  // Circular triads per content (image units only: an algorithm unit repeats its conditions).
  std::vector<double> zeta_sum(n, 0.0);
  for (const Unit& u : units) {
    if (u.algorithms || u.content < 0 || u.conditions.size() < 3) continue;
    const std::vector<ComparisonMatrix> m = unit_matrices(d, u);
    for (size_t p = 0; p < n; ++p)
      if (const auto c = circular_triads(m[p])) {
        ++out[p].triad_units;
        out[p].circular_triads += static_cast<int>(std::lround(c->triads));
        zeta_sum[p] += c->consistence;
      }
  }
  std::vector<double> medians;
  for (size_t p = 0; p < n; ++p) {
    out[p].median_rt_ms = median(rts[p]);
    if (std::isfinite(out[p].median_rt_ms)) medians.push_back(out[p].median_rt_ms);
  }
  const double panel_rt = median(medians);
  int known_l = 0;
  for (size_t p = 0; p < n; ++p) known_l += std::isfinite(outliers.log_likelihood[p]);
  const ScreeningThresholds& th = opt.screening;
  for (size_t p = 0; p < n; ++p) {
    ParticipantScreening& s = out[p];
    s.participant = d.participants[p];
    s.consistency = s.both_orders ? static_cast<double>(s.consistent) / s.both_orders : kNaN;
    s.agreement = s.both_orders ? static_cast<double>(s.agreeing) / s.both_orders : kNaN;
    s.consistence = s.triad_units ? zeta_sum[p] / s.triad_units : kNaN;
    s.inconsistent = s.both_orders > 0 && s.consistency < opt.min_consistency;
    s.log_likelihood = outliers.log_likelihood[p];
    s.dist_l_known = known_l >= kMinOutlierParticipants && std::isfinite(s.log_likelihood);
    s.dist_l = s.dist_l_known ? outliers.dist_l[p] : kNaN;
    s.outlier = s.dist_l_known && s.dist_l > opt.outlier_dist;
    s.rt_ratio = panel_rt > 0 && medians.size() >= 3 ? s.median_rt_ms / panel_rt : kNaN;
    if (s.triad_units && s.consistence < th.min_consistence) s.review.push_back("consistence");
    if (s.both_orders >= 3 && s.agreement < th.min_agreement) s.review.push_back("XY/YX agreement");
    if (s.dist_l_known && s.dist_l > th.max_dist_l) s.review.push_back("dist_L");
    if (std::isfinite(s.rt_ratio) && s.rt_ratio < th.min_rt_ratio)
      s.review.push_back("fast responses");
    s.recommend_review = static_cast<int>(s.review.size()) >= kReviewMeasures;
  }
  return out;
}

}  // namespace lf::analysis
