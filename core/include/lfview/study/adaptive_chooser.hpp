#pragma once
// The adaptive design in the kiosk (docs/adaptive.md): before each pending
// trial, the pair of the participant's version whose vote is expected to tell
// most, from every vote of the session so far (all participants: the votes
// file's rows, then this run's votes as they are saved).
#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "lfview/analysis/adaptive.hpp"
#include "lfview/study/schedule.hpp"
#include "lfview/study/vote_row.hpp"

namespace lf {

class AdaptiveChooser {
 public:
  // `rows`: the votes file's rows (other sessions' and training rows are skipped).
  AdaptiveChooser(const Session& session, int version, uint64_t participant_seed,
                  const std::vector<VoteRow>& rows);

  // A saved vote (of this session; others are ignored).
  void add(const VoteRow& row);
  // The next trial: the pair with the largest expected information gain, in
  // the order it has been shown less often in the session (XY first).
  Trial next();

 private:
  const Session& session_;
  std::vector<std::pair<const SessionTest*, const SessionPair*>> pairs_;
  std::vector<analysis::PairCandidate> candidates_;
  std::vector<analysis::ComparisonMatrix> wins_;  // per content
  std::vector<int> xy_shown_, yx_shown_;          // per candidate
  std::map<std::string, size_t> by_pair_id_;
  uint64_t seed_ = 0;
  uint64_t chosen_ = 0;
};

}  // namespace lf
