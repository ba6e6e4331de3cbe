#include "lfview/analysis/test_tables.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <map>
#include <set>

namespace lf::analysis {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

std::string class_of(const Dataset& d, int stimulus, bool a_side) {
  if (d.has_algorithms()) return d.stimuli[stimulus].algorithm;
  return a_side ? "image A" : "image B";
}

std::string parameter(const Stimulus& s, const std::string& key) {
  if (key == "algorithm") return s.algorithm;
  for (const auto& [k, v] : s.parameters)
    if (k == key) return v;
  return "";
}

bool numeric(const std::string& s, double* out) {
  if (s.empty()) return false;
  char* end = nullptr;
  const double v = std::strtod(s.c_str(), &end);
  if (end != s.c_str() + s.size()) return false;
  *out = v;
  return true;
}

void fill_classes(const Dataset& d, TestTables& t) {
  std::vector<std::string> names;
  std::map<std::string, std::set<char>> sides;
  auto add = [&](const std::string& n, char side) {
    if (std::find(names.begin(), names.end(), n) == names.end()) names.push_back(n);
    sides[n].insert(side);
  };
  for (const GroupRow& g : t.groups) {
    const PairInfo& p = d.pairs[g.pair];
    add(class_of(d, p.a, true), '-');
    add(class_of(d, p.b, false), '+');
  }
  const double total = static_cast<double>(t.presentations.size());
  for (const auto& n : names) {
    ClassRow r;
    r.name = n;
    if (sides[n].size() == 1) r.side = std::string(1, *sides[n].begin());
    t.classes.push_back(r);
  }
  t.draws.name = "Draw";
  std::vector<double> conf_sum(names.size(), 0.0);
  double draw_conf = 0;
  for (const PresentationRow& pr : t.presentations) {
    const PairInfo& p = d.pairs[pr.pair];
    if (pr.stats.winner == Winner::Draw) {
      t.draws.winning_pairs += 1, draw_conf += pr.stats.confidence;
      continue;
    }
    const bool a = pr.stats.winner == Winner::A;
    const std::string n = class_of(d, a ? p.a : p.b, a);
    const size_t k = std::find(names.begin(), names.end(), n) - names.begin();
    t.classes[k].winning_pairs += 1;
    conf_sum[k] += pr.stats.confidence;
  }
  for (size_t k = 0; k < names.size(); ++k) {
    ClassRow& r = t.classes[k];
    r.share = total > 0 ? 100 * r.winning_pairs / total : 0;
    r.confidence = r.winning_pairs > 0 ? conf_sum[k] / r.winning_pairs : kNaN;
  }
  t.draws.share = total > 0 ? 100 * t.draws.winning_pairs / total : 0;
  t.draws.confidence = t.draws.winning_pairs > 0 ? draw_conf / t.draws.winning_pairs : kNaN;
  for (const GroupRow& g : t.groups) {
    const PairInfo& p = d.pairs[g.pair];
    switch (g.stats.winner) {
      case GroupWinner::Inconclusive:
        ++t.inconclusive_groups;
        break;
      case GroupWinner::Draw:
        ++t.draw_groups;
        break;
      case GroupWinner::A:
      case GroupWinner::B: {
        const bool a = g.stats.winner == GroupWinner::A;
        const std::string n = class_of(d, a ? p.a : p.b, a);
        t.classes[std::find(names.begin(), names.end(), n) - names.begin()].winning_groups += 1;
        break;
      }
    }
  }
  const double groups = static_cast<double>(t.groups.size());
  for (ClassRow& r : t.classes) r.group_share = groups > 0 ? 100 * r.winning_groups / groups : 0;
}

ContentTables content_tables(const Dataset& d, const TestTables& t, int content) {
  ContentTables c;
  c.content = content;
  std::vector<int> stimuli;
  for (size_t g = 0; g < t.groups.size(); ++g) {
    const PairInfo& p = d.pairs[t.groups[g].pair];
    if (p.content != content) continue;
    c.groups.push_back(static_cast<int>(g));
    for (int s : {p.a, p.b})
      if (std::find(stimuli.begin(), stimuli.end(), s) == stimuli.end()) stimuli.push_back(s);
  }
  // Parameters (and the algorithm) whose values differ between the images.
  std::vector<std::string> keys;
  if (d.has_algorithms()) {
    keys.push_back("algorithm");
    for (int s : stimuli)
      for (const auto& kv : d.stimuli[s].parameters)
        if (std::find(keys.begin(), keys.end(), kv.first) == keys.end()) keys.push_back(kv.first);
  }
  for (const auto& k : keys) {
    std::set<std::string> values;
    for (int s : stimuli) values.insert(parameter(d.stimuli[s], k));
    if (values.size() > 1) c.varied.push_back(k);
  }
  for (int s : stimuli) {
    ImageWins w;
    w.stimulus = s;
    for (const auto& k : c.varied)
      w.label += (w.label.empty() ? "" : ", ") + k + "=" + parameter(d.stimuli[s], k);
    if (w.label.empty()) w.label = d.stimuli[s].label;
    c.images.push_back(w);
  }
  for (const PresentationRow& pr : t.presentations) {
    const PairInfo& p = d.pairs[pr.pair];
    if (p.content != content) continue;
    ++c.presentations;
    const WinningPairs w = winning_pairs(pr.stats.winner);
    for (ImageWins& iw : c.images) {
      if (iw.stimulus == p.a) iw.winning_pairs += w.a;
      if (iw.stimulus == p.b) iw.winning_pairs += w.b;
    }
  }
  for (ImageWins& iw : c.images)
    iw.share = c.presentations ? 100 * iw.winning_pairs / c.presentations : 0;
  // Order by the first varied parameter when it is numeric (PS 7, 9, 11 ...).
  if (!c.varied.empty()) {
    bool all_numeric = true;
    std::map<int, double> value;
    for (const ImageWins& iw : c.images) {
      double v = 0;
      all_numeric &= numeric(parameter(d.stimuli[iw.stimulus], c.varied.front()), &v);
      value[iw.stimulus] = v;
    }
    if (all_numeric)
      std::stable_sort(c.images.begin(), c.images.end(),
                       [&](const ImageWins& x, const ImageWins& y) {
                         return value[x.stimulus] < value[y.stimulus];
                       });
  }
  return c;
}

// By level only where levels are known (a session names each image's
// parameters): without one, the k-th image of two contents may be different algorithms.
std::vector<AverageTable> averages(const std::vector<ContentTables>& contents, bool levels_known) {
  std::vector<AverageTable> out;
  if (contents.size() < 2) return out;
  std::set<std::string> first;
  for (const auto& iw : contents.front().images) first.insert(iw.label);
  bool same = true;
  for (const auto& c : contents) {
    std::set<std::string> labels;
    for (const auto& iw : c.images) labels.insert(iw.label);
    same &= labels == first && labels.size() == c.images.size();
  }
  if (same) {
    AverageTable t;
    t.title = "all contents";
    for (const auto& iw : contents.front().images) t.rows.push_back({iw.label, 0, 0});
    for (const auto& c : contents)
      for (const auto& iw : c.images)
        for (auto& r : t.rows)
          if (r.label == iw.label) r.share += iw.share, ++r.contents;
    for (auto& r : t.rows) r.share /= r.contents;
    out.push_back(t);
    return out;
  }
  // By level: the k-th image (in parameter order) of every content with the
  // same number of images.
  if (!levels_known) return out;
  std::map<size_t, std::vector<const ContentTables*>> by_size;
  for (const auto& c : contents) by_size[c.images.size()].push_back(&c);
  for (const auto& [size, list] : by_size) {
    if (list.size() < 2) continue;
    AverageTable t;
    t.title = "contents with " + std::to_string(size) + " levels";
    for (size_t k = 0; k < size; ++k) {
      AverageRow r;
      std::vector<std::string> labels;
      for (const ContentTables* c : list) {
        r.share += c->images[k].share;
        ++r.contents;
        if (std::find(labels.begin(), labels.end(), c->images[k].label) == labels.end())
          labels.push_back(c->images[k].label);
      }
      r.share /= r.contents;
      r.label = "level " + std::to_string(k + 1) + " (";
      for (size_t i = 0; i < labels.size(); ++i) r.label += (i ? " | " : "") + labels[i];
      r.label += ")";
      t.rows.push_back(r);
    }
    out.push_back(t);
  }
  return out;
}

}  // namespace

TestTables test_tables(const Dataset& d, int test) {
  TestTables t;
  t.test = test;
  const TestInfo& info = d.tests.at(test);
  std::map<std::pair<int, int>, std::vector<int>> votes;  // (pair, order) -> normalised scores
  for (const Judgement& j : d.judgements)
    votes[{j.pair, static_cast<int>(j.order)}].push_back(j.normalized);
  double is_sum = 0;
  for (int p : info.pairs) {
    GroupRow g;
    g.pair = p;
    for (Order o : {Order::XY, Order::YX}) {
      auto it = votes.find({p, static_cast<int>(o)});
      if (it == votes.end()) continue;
      const PresentationStats s = presentation_stats(it->second);
      t.presentations.push_back({p, o, s});
      is_sum += s.score;
      (o == Order::XY ? g.xy : g.yx) = s;
    }
    if (!g.xy && !g.yx) continue;
    g.stats = group_stats(g.xy ? &*g.xy : nullptr, g.yx ? &*g.yx : nullptr);
    t.groups.push_back(g);
  }
  t.overall_score =
      t.presentations.empty() ? kNaN : is_sum / static_cast<double>(t.presentations.size());
  if (d.has_algorithms()) {
    for (int p : info.pairs)
      t.compares_classes |= d.stimuli[d.pairs[p].a].algorithm != d.stimuli[d.pairs[p].b].algorithm;
  } else {
    t.compares_classes = true;
  }
  if (t.compares_classes) fill_classes(d, t);
  if (!(t.compares_classes && d.has_algorithms())) {
    for (int c : info.contents) t.contents.push_back(content_tables(d, t, c));
    t.averages = averages(t.contents, d.from_session);
  }
  return t;
}

}  // namespace lf::analysis
