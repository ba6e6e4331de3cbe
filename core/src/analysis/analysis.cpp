#include "lfview/analysis/analysis.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <set>

#include "lfview/util/error.hpp"
#include "unit_helpers.hpp"

namespace lf::analysis {
namespace {

bool algorithm_test(const Dataset& d, int test) {
  if (!d.has_algorithms()) return false;
  for (int p : d.tests[test].pairs)
    if (d.stimuli[d.pairs[p].a].algorithm != d.stimuli[d.pairs[p].b].algorithm) return true;
  return false;
}

}  // namespace

bool in_unit(const Dataset& d, const Unit& u, int pair) {
  const PairInfo& p = d.pairs[pair];
  return p.test == u.test && (u.content < 0 || p.content == u.content);
}

int condition_of(const Dataset& d, const Unit& u, int stimulus) {
  if (u.algorithms) {
    const auto it =
        std::find(u.conditions.begin(), u.conditions.end(), d.stimuli[stimulus].algorithm);
    return it == u.conditions.end() ? -1 : static_cast<int>(it - u.conditions.begin());
  }
  const auto it = std::find(u.stimuli.begin(), u.stimuli.end(), stimulus);
  return it == u.stimuli.end() ? -1 : static_cast<int>(it - u.stimuli.begin());
}

std::vector<Unit> analysis_units(const Dataset& d, int test) {
  std::vector<Unit> units;
  const TestInfo& info = d.tests.at(test);
  if (algorithm_test(d, test)) {
    std::vector<std::string> all;
    for (int c : info.contents) {
      Unit u;
      u.test = test, u.content = c, u.name = d.contents[c], u.algorithms = true;
      for (int p : info.pairs)
        if (d.pairs[p].content == c)
          for (int s : {d.pairs[p].a, d.pairs[p].b}) {
            const std::string& alg = d.stimuli[s].algorithm;
            if (std::find(u.conditions.begin(), u.conditions.end(), alg) == u.conditions.end())
              u.conditions.push_back(alg);
            if (std::find(all.begin(), all.end(), alg) == all.end()) all.push_back(alg);
          }
      units.push_back(u);
    }
    if (info.contents.size() > 1) {
      Unit u;
      u.test = test, u.content = -1, u.name = "all contents", u.algorithms = true,
      u.conditions = all;
      units.push_back(u);
    }
    return units;
  }
  // Images in the order and with the labels of the per-content tables
  // (the parameters that vary, sorted by value).
  const TestTables tables = test_tables(d, test);
  for (const ContentTables& ct : tables.contents) {
    const int c = ct.content;
    std::vector<int> stimuli;
    std::vector<std::string> labels;
    for (const ImageWins& iw : ct.images)
      stimuli.push_back(iw.stimulus), labels.push_back(iw.label);
    std::vector<std::pair<int, int>> edges;
    for (int p : info.pairs)
      if (d.pairs[p].content == c) edges.push_back({d.pairs[p].a, d.pairs[p].b});
    // Connected parts: images never compared, even indirectly, have no
    // common scale.
    std::map<int, int> part;
    int parts = 0;
    for (int s : stimuli) {
      if (part.count(s)) continue;
      std::vector<int> stack = {s};
      part[s] = parts;
      while (!stack.empty()) {
        const int x = stack.back();
        stack.pop_back();
        for (auto [a, b] : edges) {
          const int y = a == x ? b : b == x ? a : -1;
          if (y >= 0 && !part.count(y)) part[y] = parts, stack.push_back(y);
        }
      }
      ++parts;
    }
    for (int k = 0; k < parts; ++k) {
      Unit u;
      u.test = test, u.content = c;
      u.name = d.contents[c] + (parts > 1 ? " (part " + std::to_string(k + 1) + ")" : "");
      for (size_t i = 0; i < stimuli.size(); ++i)
        if (part[stimuli[i]] == k)
          u.stimuli.push_back(stimuli[i]), u.conditions.push_back(labels[i]);
      units.push_back(u);
    }
  }
  return units;
}

std::vector<ComparisonMatrix> unit_matrices(const Dataset& d, const Unit& u) {
  const int n = static_cast<int>(u.conditions.size());
  std::vector<ComparisonMatrix> m(d.participants.size(), ComparisonMatrix(n));
  for (const Judgement& j : d.judgements) {
    if (!in_unit(d, u, j.pair)) continue;
    const PairInfo& p = d.pairs[j.pair];
    const int ca = condition_of(d, u, p.a), cb = condition_of(d, u, p.b);
    if (ca < 0 || cb < 0 || ca == cb) continue;
    ComparisonMatrix& w = m[j.participant];
    if (j.normalized > 0)
      w(cb, ca) += 1;
    else if (j.normalized < 0)
      w(ca, cb) += 1;
    else
      w(ca, cb) += 0.5, w(cb, ca) += 0.5;
  }
  return m;
}

Analysis analyze(const Dataset& d, const AnalysisOptions& opt) {
  if (opt.bootstrap < 1)
    throw InputError("--bootstrap must be at least 1 (got " + std::to_string(opt.bootstrap) + ")");
  Analysis a;
  a.options = opt;
  a.options.progress = nullptr;  // the caller's, not part of the result
  for (size_t t = 0; t < d.tests.size(); ++t) {
    a.tests.push_back(test_tables(d, static_cast<int>(t)));
    for (Unit& u : analysis_units(d, static_cast<int>(t))) a.units.push_back(std::move(u));
  }
  std::vector<OutlierGroup> groups;
  for (size_t k = 0; k < a.units.size(); ++k) {
    // The outlier analysis after the loop costs about one more unit.
    if (opt.progress) opt.progress(double(k) / double(a.units.size() + 1));
    const Unit& u = a.units[k];
    a.scheffe.push_back(scheffe_for(d, u, static_cast<int>(k)));
    if (u.conditions.size() < 2) continue;
    const std::vector<ComparisonMatrix> all = unit_matrices(d, u);
    OutlierGroup g;
    ComparisonMatrix total(static_cast<int>(u.conditions.size()));
    for (size_t p = 0; p < all.size(); ++p) {
      double trials = 0;
      for (double v : all[p].data) trials += v;
      if (trials > 0)
        g.matrices.push_back(all[p]), g.observers.push_back(static_cast<int>(p)), total += all[p];
    }
    if (g.matrices.empty()) continue;
    JodScale j;
    j.unit = static_cast<int>(k);
    j.observers = static_cast<int>(g.matrices.size());
    BootstrapOptions bo;
    bo.resamples = opt.bootstrap;
    bo.seed = opt.seed + 7919 * k;  // each unit its own stream, reproducible from --seed
    j.result = pw_scale_bootstrap(g.matrices, bo);
    j.unanimous_only = true;
    for (int x = 0; x < total.n; ++x)
      for (int y = 0; y < total.n; ++y) j.unanimous_only &= !(total(x, y) > 0 && total(y, x) > 0);
    a.jod.push_back(std::move(j));
    if (u.content >= 0) groups.push_back(std::move(g));  // "all contents" would count votes twice
  }
  // Observer screening.
  const OutlierResult out = pw_outlier_analysis(groups, static_cast<int>(d.participants.size()));
  a.screening = screen_participants(d, a.units, out, opt);
  return a;
}

}  // namespace lf::analysis
