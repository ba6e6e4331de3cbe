#include "bench/designs.hpp"

#include <algorithm>
#include <sstream>

#include "bench/probe.hpp"
#include "bench/report_parts.hpp"
#include "lfview/analysis/adaptive.hpp"

namespace lfapp::bench {
namespace {

namespace la = lf::analysis;
using report::fixed;
using report::num;

// One choose_pair() on a matrix holding `trials` votes spread over every pair
// (what the kiosk computes as the interstitial begins), median of 11 runs.
double adaptive_choice_ms(int conditions, int trials) {
  la::ComparisonMatrix w(conditions);
  std::vector<la::PairCandidate> pairs;
  const double per_pair = trials / double(conditions * (conditions - 1));
  for (int i = 0; i < conditions; ++i)
    for (int j = i + 1; j < conditions; ++j)
      pairs.push_back({0, i, j}), w(i, j) = 2 * per_pair * 0.75, w(j, i) = 2 * per_pair * 0.25;
  std::vector<double> times;
  for (int k = 0; k < 11; ++k) {
    const auto t0 = Clock::now();
    la::choose_pair({w}, pairs, std::uint64_t(k));
    times.push_back(elapsed_ms(t0));
  }
  return summarize(times).median;
}

std::string rmse_cell(const la::DesignComparison::Design& d) {
  return fixed(d.mean(), 3) + " (" + fixed(d.min(), 3) + "-" + fixed(d.max(), 3) + ")";
}

std::string ratio_cell(const la::DesignComparison& c, la::DesignKind other) {
  return fixed(c.adaptive_ratio(other), 2) + " (lower in " +
         std::to_string(c.adaptive_lower(other)) + "/" +
         std::to_string(c.design(other).rmse.size()) + ")";
}

std::string percent_below(double ratio) {
  return fixed(100 * (1 - ratio), 0) + " %";
}

}  // namespace

DesignRows run_designs(const std::vector<double>& truth, const std::vector<int>& trials, int seeds,
                       std::uint64_t first_seed, const std::function<void(double)>& progress) {
  DesignRows rows;
  rows.seeds = seeds;
  for (size_t i = 0; i < trials.size(); ++i) {
    if (progress) progress(double(i) / double(trials.size()));
    rows.comparisons.push_back(la::compare_designs(truth, trials[i], seeds, first_seed));
  }
  if (!trials.empty()) {
    rows.choice_trials = *std::max_element(trials.begin(), trials.end());
    rows.choice_ms = adaptive_choice_ms(static_cast<int>(truth.size()), rows.choice_trials);
  }
  return rows;
}

std::string designs_markdown(const DesignRows& rows) {
  if (rows.empty()) return "";
  const la::DesignComparison& first = rows.comparisons.front();
  std::ostringstream md;
  md << "| trials | adaptive JOD RMSE | random | full | adaptive / random | adaptive / full |\n";
  md << "|---:|---:|---:|---:|---:|---:|\n";
  for (const la::DesignComparison& c : rows.comparisons)
    md << "| " << c.trials << " | " << rmse_cell(c.design(la::DesignKind::Adaptive)) << " | "
       << rmse_cell(c.design(la::DesignKind::Random)) << " | "
       << rmse_cell(c.design(la::DesignKind::Full)) << " | "
       << ratio_cell(c, la::DesignKind::Random) << " | " << ratio_cell(c, la::DesignKind::Full)
       << " |\n";
  std::string truth;
  for (double v : first.truth) truth += (truth.empty() ? "" : ", ") + num(v);
  const la::DesignComparison& largest =
      *std::max_element(rows.comparisons.begin(), rows.comparisons.end(),
                        [](const auto& a, const auto& b) { return a.trials < b.trials; });
  md << "\nCareful simulated voters on " << first.truth.size() << " conditions of true JOD "
     << truth << "; each cell the mean JOD RMSE of the fitted scale against the truth (min-max) "
     << "over " << rows.seeds << " seeds (" << first.first_seed << ".."
     << first.first_seed + std::uint64_t(rows.seeds) - 1
     << "); a ratio is the adaptive mean over the other design's (below 1: adaptive closer), "
        "with the seeds where adaptive was lower. At "
     << largest.trials << " trials the adaptive scale's RMSE is "
     << percent_below(largest.adaptive_ratio(la::DesignKind::Random))
     << " below the random design's and "
     << percent_below(largest.adaptive_ratio(la::DesignKind::Full))
     << " below the full design's. One adaptive choice (" << first.truth.size() << " conditions, "
     << rows.choice_trials << " votes in) takes " << num(rows.choice_ms, 2)
     << " ms (median of 11), inside the 500 ms interstitial.\n";
  return md.str();
}

std::string designs_csv(const DesignRows& rows) {
  std::ostringstream s;
  s << "trials,seeds,first_seed,design,mean_rmse_jod,min_rmse_jod,max_rmse_jod,adaptive_ratio,"
       "adaptive_lower_seeds\n";
  for (const la::DesignComparison& c : rows.comparisons)
    for (const la::DesignComparison::Design& d : c.designs)
      s << c.trials << "," << d.rmse.size() << "," << c.first_seed << "," << la::design_name(d.kind)
        << "," << num(d.mean(), 6) << "," << num(d.min(), 6) << "," << num(d.max(), 6) << ","
        << num(c.adaptive_ratio(d.kind), 6) << "," << c.adaptive_lower(d.kind) << "\n";
  return s.str();
}

}  // namespace lfapp::bench
