// Scheffe's ANOVA for one analysis unit: gathering the votes into Ura's
// design (who counts as a subject) before scheffe_ura, or Nakaya's when each
// pair was shown in one order only.
#include <map>
#include <set>
#include <string>
#include <vector>

#include "unit_helpers.hpp"

namespace lf::analysis {

ScheffeUnit scheffe_for(const Dataset& d, const Unit& u, int unit_index) {
  ScheffeUnit s;
  s.unit = unit_index;
  const int t = static_cast<int>(u.conditions.size());
  if (t < 2) {
    s.skipped = "only one condition";
    return s;
  }
  // Per participant: ordered (left, right) condition pair -> first-favouring scores.
  std::map<int, std::map<std::pair<int, int>, std::vector<double>>> by_participant;
  std::map<std::pair<int, int>, std::map<int, std::pair<int, int>>>
      blocks;  // (participant, pair) -> order -> cells
  for (const Judgement& j : d.judgements) {
    if (!in_unit(d, u, j.pair)) continue;
    const PairInfo& p = d.pairs[j.pair];
    const int ca = condition_of(d, u, p.a), cb = condition_of(d, u, p.b);
    if (ca < 0 || cb < 0 || ca == cb) continue;
    const int left = j.order == Order::XY ? ca : cb, right = j.order == Order::XY ? cb : ca;
    by_participant[j.participant][{left, right}].push_back(-static_cast<double>(j.score));
  }
  // Subjects are participants who judged every ordered pair exactly once.
  std::vector<GradedComparison> data;
  int complete = 0, excluded = 0;
  for (const auto& [participant, cells] : by_participant) {
    bool ok = true;
    for (int i = 0; i < t && ok; ++i)
      for (int j = 0; j < t && ok; ++j)
        if (i != j) {
          const auto it = cells.find({i, j});
          ok = it != cells.end() && it->second.size() == 1;
        }
    if (!ok) {
      ++excluded;
      continue;
    }
    for (const auto& [ij, scores] : cells)
      data.push_back({complete, ij.first, ij.second, scores.front()});
    s.subject_participants.push_back(participant);
    ++complete;
  }
  if (complete >= 2) {
    s.subjects = "participant";
    s.excluded = excluded;
    s.participants = complete;
    s.result = scheffe_ura(t, complete, data);
    return s;
  }
  if (u.algorithms && t == 2) {
    // Algorithm comparison: each participant's two presentations of one
    // pair form a block (a "subject" of Ura's design).
    std::map<std::pair<int, int>, std::vector<const Judgement*>> per_block;
    for (const Judgement& j : d.judgements)
      if (in_unit(d, u, j.pair)) {
        const PairInfo& p = d.pairs[j.pair];
        const int ca = condition_of(d, u, p.a), cb = condition_of(d, u, p.b);
        if (ca >= 0 && cb >= 0 && ca != cb) per_block[{j.participant, j.pair}].push_back(&j);
      }
    data.clear();
    int n = 0, incomplete = 0;
    std::set<int> who;
    for (const auto& [key, js] : per_block) {
      if (js.size() != 2 || js[0]->order == js[1]->order) {
        ++incomplete;
        continue;
      }
      for (const Judgement* j : js) {
        const PairInfo& p = d.pairs[j->pair];
        const int ca = condition_of(d, u, p.a), cb = condition_of(d, u, p.b);
        const int left = j->order == Order::XY ? ca : cb, right = j->order == Order::XY ? cb : ca;
        data.push_back({n, left, right, -static_cast<double>(j->score)});
      }
      who.insert(key.first);
      ++n;
    }
    if (n >= 2) {
      s.subjects = "participant x pair";
      s.subject_participants.clear();
      s.excluded = incomplete;
      s.participants = static_cast<int>(who.size());
      s.result = scheffe_ura(t, n, data);
      return s;
    }
  }
  // One order per pair (no XY/YX repetition): Nakaya's variation, with
  // participants who judged every unordered pair exactly once.
  data.clear();
  std::vector<int> nakaya_participants;
  for (const auto& [participant, cells] : by_participant) {
    bool ok = true;
    for (int i = 0; i < t && ok; ++i)
      for (int j = i + 1; j < t && ok; ++j) {
        size_t count = 0;
        for (const auto& key : {std::make_pair(i, j), std::make_pair(j, i)}) {
          const auto it = cells.find(key);
          if (it != cells.end()) count += it->second.size();
        }
        ok = count == 1;
      }
    if (!ok) continue;
    const int l = static_cast<int>(nakaya_participants.size());
    for (const auto& [ij, scores] : cells) data.push_back({l, ij.first, ij.second, scores.front()});
    nakaya_participants.push_back(participant);
  }
  if (nakaya_participants.size() >= 2) {
    s.subjects = "participant";
    s.subject_participants = nakaya_participants;
    s.participants = static_cast<int>(nakaya_participants.size());
    s.excluded = static_cast<int>(by_participant.size() - nakaya_participants.size());
    s.result = scheffe_nakaya(t, static_cast<int>(nakaya_participants.size()), data);
    return s;
  }
  s.skipped = complete + excluded == 0 ? "no votes"
                                       : "no two participants judged every ordered pair of the " +
                                             std::to_string(t) + " conditions exactly once";
  s.excluded = excluded;
  return s;
}

}  // namespace lf::analysis
