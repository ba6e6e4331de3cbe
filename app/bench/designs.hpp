#pragma once
// The bench's design rows, also printed by `lfview simulate designs`: the
// adaptive, random and full designs on simulated careful voters
// (lf::analysis::compare_designs), JOD RMSE against the truth for the same
// number of trials over several seeds, and the time of one adaptive choice.
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "lfview/analysis/simulate.hpp"

namespace lfapp::bench {

struct DesignRows {
  std::vector<lf::analysis::DesignComparison> comparisons;  // one per number of trials
  int seeds = 0;
  // One choice with the largest number of trials' votes in, median of a few runs.
  double choice_ms = 0;
  int choice_trials = 0;
  bool empty() const { return comparisons.empty(); }
};

// `progress` (may be empty) gets the share done before each number of trials.
DesignRows run_designs(const std::vector<double>& truth, const std::vector<int>& trials, int seeds,
                       std::uint64_t first_seed = 1,
                       const std::function<void(double)>& progress = {});

// A Markdown table (one row per number of trials: each design's mean RMSE
// (min-max), adaptive / random and adaptive / full with the seeds where
// adaptive is lower) and a sentence saying by how much at the largest budget.
std::string designs_markdown(const DesignRows& rows);
// One line per number of trials and design (bench-designs.csv).
std::string designs_csv(const DesignRows& rows);

}  // namespace lfapp::bench
