#pragma once
// Reading the votes files of ../shared/spec/voting.md for the analysis:
// every row is checked (lf::parse_vote_row, as the kiosk does), and every bad
// row is kept with its file and line so that the analysis can refuse (or,
// when asked, skip and count them).
#include <string>
#include <string_view>
#include <vector>

#include "lfview/study/vote_row.hpp"

namespace lf::analysis {

enum class Order { XY, YX };  // XY: image A on the left

struct VoteRecord {
  std::string file;
  int line = 0;
  std::string participant, session, version, trial, pair_id;
  Order order = Order::XY;
  std::string left, right;
  int score = 0;  // as voted: the right image rated against the left one
  long long rt_ms = 0;
  bool training() const { return !trial.empty() && trial[0] == 'T'; }
  // Normalised (spec "Analysis"): > 0 favours image B, < 0 image A.
  int normalized() const { return order == Order::XY ? score : -score; }
  const std::string& image_a() const { return order == Order::XY ? left : right; }
  const std::string& image_b() const { return order == Order::XY ? right : left; }
};

struct BadRow {
  std::string file;
  int line = 0;
  std::string reason;
  std::string message() const { return file + ":" + std::to_string(line) + ": " + reason; }
};

struct VoteTable {
  std::vector<VoteRecord> votes;  // good rows, training rows included
  std::vector<BadRow> bad;
  std::vector<std::string> files;
};

inline constexpr const char* kVotesHeaderLine = lf::kVotesHeader;

// Parses one file's text. The header must be exactly the spec's (else
// lf::InputError naming the file): a different file is not "bad rows".
void parse_votes_text(std::string_view text, const std::string& file, VoteTable& table);
// Reads the files, then checks what only all rows together show: a pair_id
// whose images change, the same participant voting one presentation twice.
VoteTable read_votes(const std::vector<std::string>& files);
void check_consistency(VoteTable& table);

}  // namespace lf::analysis
