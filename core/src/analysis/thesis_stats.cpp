#include "lfview/analysis/thesis_stats.hpp"

#include <cmath>

#include "lfview/util/error.hpp"

namespace lf::analysis {

PresentationStats presentation_stats(const std::vector<int>& x) {
  if (x.empty()) throw InputError("presentation statistics need at least one vote");
  PresentationStats s;
  s.n = static_cast<int>(x.size());
  double sum = 0;
  int neg = 0, pos = 0;
  for (int v : x) {
    if (v < -3 || v > 3) throw InputError("score " + std::to_string(v) + " is outside -3..3");
    sum += v;
    neg += v<0, pos += v> 0;
  }
  s.mean = sum / s.n;
  double var = 0;
  for (int v : x) var += (v - s.mean) * (v - s.mean);
  s.sd = std::sqrt(var / s.n);
  // Votes within u +- 2 s; a tiny tolerance so that a vote exactly on the
  // bound is not lost to rounding of s.
  const double tol = 1e-12 * (1 + std::abs(s.mean));
  double kept_sum = 0;
  for (int v : x)
    if (std::abs(v - s.mean) <= 2 * s.sd + tol) kept_sum += v, ++s.kept;
  s.score = kept_sum / s.kept;  // never empty: the vote nearest the mean is within 1 s
  s.negative_confidence = 100.0 * neg / s.n;
  s.positive_confidence = 100.0 * pos / s.n;
  s.confidence = std::max(s.negative_confidence, s.positive_confidence);
  s.winner = neg > pos ? Winner::A : neg < pos ? Winner::B : Winner::Draw;
  return s;
}

GroupStats group_stats(const PresentationStats* xy, const PresentationStats* yx) {
  GroupStats g;
  if (!xy && !yx) throw InputError("a group needs at least one of its presentations");
  const PresentationStats* parts[2] = {xy, yx};
  int count = 0;
  for (const PresentationStats* p : parts) {
    if (!p) continue;
    g.confidence += p->confidence;
    g.score += p->score;
    const WinningPairs w = winning_pairs(p->winner);
    g.wins_a += w.a, g.wins_b += w.b;
    ++count;
  }
  g.confidence /= count;
  g.score /= count;
  g.complete = xy && yx;
  if (g.complete && xy->winner == yx->winner)
    g.winner = xy->winner == Winner::A   ? GroupWinner::A
               : xy->winner == Winner::B ? GroupWinner::B
                                         : GroupWinner::Draw;
  return g;
}

WinningPairs winning_pairs(Winner w) {
  switch (w) {
    case Winner::A:
      return {1, 0};
    case Winner::B:
      return {0, 1};
    case Winner::Draw:
      return {0.5, 0.5};
  }
  return {};
}

}  // namespace lf::analysis
