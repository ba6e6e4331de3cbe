#pragma once
// The thesis's statistics of paired-comparison votes (chapter 6, eq. 34-46),
// with the evident slips corrected as ../shared/spec/voting.md says. Scores
// here are normalised: > 0 favours image B, < 0 image A.
#include <vector>

namespace lf::analysis {

enum class Winner { A, B, Draw };
enum class GroupWinner { A, B, Draw, Inconclusive };

// One presentation (a pair in one order) and its N votes.
struct PresentationStats {
  int n = 0;
  double mean = 0;   // u(i), eq. 34
  double sd = 0;     // s(i), population standard deviation, eq. 35
  double score = 0;  // IS(i): mean of the votes within u +- 2 s, eq. 36 (divided by the votes kept)
  int kept = 0;      // votes within u +- 2 s
  double negative_confidence = 0;  // INC(i): % of participants voting < 0 (eq. 37)
  double positive_confidence = 0;  // IPC(i): % voting > 0 (eq. 38)
  double confidence = 0;           // IC(i) = max(INC, IPC) (eq. 39)
  Winner winner = Winner::Draw;    // IW(i) (eq. 40)
};

// Throws lf::InputError for no votes or a score outside -3..3.
PresentationStats presentation_stats(const std::vector<int>& normalized_scores);

// The two presentations (XY and YX) of one pair (eq. 42-44): GC and GS are
// the means of IC and IS, the winner is the common winner or inconclusive.
// A missing presentation (null) makes the group inconclusive; GC and GS are
// then those of the one present.
struct GroupStats {
  double confidence = 0;  // GC
  double score = 0;       // GS
  GroupWinner winner = GroupWinner::Inconclusive;
  bool complete = false;          // both orders present
  double wins_a = 0, wins_b = 0;  // winning presentations, a draw counting 1/2 to each
};
GroupStats group_stats(const PresentationStats* xy, const PresentationStats* yx);

// Winning-pair counts (tables 9-40): a presentation won counts 1 for its
// winner; a draw counts 1/2 to each image.
struct WinningPairs {
  double a = 0, b = 0;
};
WinningPairs winning_pairs(Winner w);

}  // namespace lf::analysis
