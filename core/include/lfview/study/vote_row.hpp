#pragma once
// One row of a votes file (spec voting.md): its columns, how it is written and
// how it is read and checked. The kiosk (votes_file.hpp) and the analysis
// (analysis/votes.hpp) both read rows with these functions.
#include <cstdint>
#include <string>
#include <vector>

#include "lfview/util/csv.hpp"

namespace lf {

inline constexpr const char* kVotesHeader =
    "participant,session,version,trial,pair_id,order,left,right,score,rt_ms,time_utc";

struct VoteRow {
  std::string participant, session;
  int version = 1;
  std::string trial;  // "1", "2", ... or "T1", ... for training
  std::string pair_id;
  std::string order;  // "XY" or "YX"
  std::string left, right;
  int score = 0;      // -3..3, the right image rated against the left one
  int64_t rt_ms = 0;  // from the pair appearing to the vote
  std::string time_utc;
  int line = 0;  // line in the file it was read from (0 for a new row)

  bool training() const { return !trial.empty() && trial[0] == 'T'; }
};

// One CSV line, with its line break.
std::string format_vote_row(const VoteRow& row);

// Throws InputError "SOURCE:LINE: ..." unless the first record is exactly the
// spec's header (a file with another header is not a votes file at all).
void require_votes_header(const std::vector<CsvRecord>& records, const std::string& source);

// Checks one record against the spec's columns: "" with `row` filled in, or
// why the record is not a vote (without file and line).
std::string parse_vote_row(const CsvRecord& record, VoteRow& row);

}  // namespace lf
