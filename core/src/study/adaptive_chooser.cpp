#include "lfview/study/adaptive_chooser.hpp"

#include <algorithm>

#include "lfview/util/error.hpp"

namespace lf {

AdaptiveChooser::AdaptiveChooser(const Session& s, int version, uint64_t seed,
                                 const std::vector<VoteRow>& rows)
    : session_(s), pairs_(version_pairs(s, version)), seed_(seed) {
  if (pairs_.empty())
    throw InputError(s.source + ": version " + std::to_string(version) + " shows no pair");
  // Each content's conditions: its images, in order of first appearance.
  std::map<std::string, int> content_of;
  std::vector<std::vector<std::string>> images;
  for (const auto& [test, pair] : pairs_) {
    const std::string& content = s.image(pair->a).content;
    auto [it, fresh] = content_of.emplace(content, int(images.size()));
    if (fresh) images.emplace_back();
    auto& list = images[size_t(it->second)];
    auto index = [&](const std::string& id) {
      auto at = std::find(list.begin(), list.end(), id);
      if (at == list.end()) return list.push_back(id), int(list.size()) - 1;
      return int(at - list.begin());
    };
    const int i = index(pair->a), j = index(pair->b);
    by_pair_id_[pair->id] = candidates_.size();
    candidates_.push_back({it->second, i, j});
  }
  for (const auto& list : images) wins_.emplace_back(int(list.size()));
  xy_shown_.assign(candidates_.size(), 0);
  yx_shown_.assign(candidates_.size(), 0);
  for (const VoteRow& r : rows) add(r);
}

void AdaptiveChooser::add(const VoteRow& r) {
  if (r.session != session_.name || (!r.trial.empty() && r.trial[0] == 'T')) return;
  const auto it = by_pair_id_.find(r.pair_id);
  if (it == by_pair_id_.end()) return;  // another version's pair
  const analysis::PairCandidate& c = candidates_[it->second];
  const bool xy = r.order == "XY";
  (xy ? xy_shown_ : yx_shown_)[it->second] += 1;
  const int towards_b = xy ? r.score : -r.score;  // normalised, as the analysis does
  analysis::ComparisonMatrix& w = wins_[size_t(c.content)];
  if (towards_b > 0)
    w(c.j, c.i) += 1;
  else if (towards_b < 0)
    w(c.i, c.j) += 1;
  else
    w(c.i, c.j) += 0.5, w(c.j, c.i) += 0.5;
}

Trial AdaptiveChooser::next() {
  const size_t k = analysis::choose_pair(wins_, candidates_, splitmix64(seed_ + chosen_++));
  const PairOrder order = yx_shown_[k] < xy_shown_[k] ? PairOrder::YX : PairOrder::XY;
  return make_trial(session_, *pairs_[k].second, order, pairs_[k].first->id);
}

}  // namespace lf
