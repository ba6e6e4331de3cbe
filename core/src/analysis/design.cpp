#include "lfview/analysis/design.hpp"

#include <algorithm>
#include <map>
#include <numeric>
#include <set>

#include "lfview/util/error.hpp"

namespace lf::analysis {
namespace {

std::string where(const VoteRecord& v) {
  return v.file + ":" + std::to_string(v.line);
}

// File name without folder and extension.
std::string stem(const std::string& path) {
  const size_t slash = path.find_last_of("/\\");
  std::string s = slash == std::string::npos ? path : path.substr(slash + 1);
  const size_t dot = s.find_last_of('.');
  if (dot != std::string::npos && dot > 0) s.resize(dot);
  return s;
}

bool separator(char c) {
  return c == '-' || c == '_' || c == '.' || c == ' ';
}

// The longest common prefix of the names that ends at a word boundary in
// every one of them ("fredo-ssp-9", "fredo-sspb-9" -> "fredo").
std::string common_word_prefix(const std::vector<std::string>& names) {
  if (names.empty()) return "";
  std::string p = names.front();
  for (const auto& n : names) {
    size_t k = 0;
    while (k < p.size() && k < n.size() && p[k] == n[k]) ++k;
    p.resize(k);
  }
  auto at_boundary = [&](size_t len) {
    for (const auto& n : names)
      if (len < n.size() && !separator(n[len])) return false;
    return true;
  };
  while (!p.empty() && !at_boundary(p.size())) p.pop_back();
  while (!p.empty() && separator(p.back())) p.pop_back();
  return p;
}

struct UnionFind {
  std::vector<int> parent;
  int find(int x) { return parent[x] == x ? x : parent[x] = find(parent[x]); }
  void join(int a, int b) { parent[find(a)] = find(b); }
};

template <class Map>
int intern(Map& m, const typename Map::key_type& key, int next) {
  auto [it, fresh] = m.emplace(key, next);
  return it->second;
}

}  // namespace

Dataset Dataset::swapped() const {
  Dataset d = *this;
  for (auto& p : d.pairs) std::swap(p.a, p.b);
  for (auto& j : d.judgements) {
    j.order = j.order == Order::XY ? Order::YX : Order::XY;
    j.normalized = -j.normalized;
  }
  return d;
}

Dataset build_dataset(const std::vector<VoteRecord>& votes, const SessionMap* session) {
  Dataset d;
  d.from_session = session != nullptr;
  std::map<std::string, int> participants;
  std::vector<const VoteRecord*> test_votes;
  std::set<std::string> training_ids;
  if (session)
    training_ids.insert(session->training_pair_ids.begin(), session->training_pair_ids.end());
  for (const VoteRecord& v : votes) {
    if (v.training() || training_ids.count(v.pair_id)) {
      ++d.training_votes;
      continue;
    }
    test_votes.push_back(&v);
  }
  if (test_votes.empty())
    throw InputError("the votes files hold no test votes (only training or nothing)");

  std::map<std::pair<std::string, std::string>, int> pair_index;  // (votes session, pair_id)
  if (session) {
    std::map<std::string, const SessionMap::Image*> by_path;
    for (const auto& im : session->images) by_path[im.path] = &im;
    std::map<std::string, std::pair<std::string, std::string>> pair_images(session->pairs.begin(),
                                                                           session->pairs.end());
    std::map<std::string, int> test_of_pair, stimulus_of_path, content_index;
    for (size_t t = 0; t < session->tests.size(); ++t) {
      d.tests.push_back({session->tests[t].id, session->tests[t].title, {}, {}});
      for (const auto& id : session->tests[t].pair_ids) test_of_pair[id] = static_cast<int>(t);
    }
    auto stimulus = [&](const std::string& path, const VoteRecord& v) {
      auto it = stimulus_of_path.find(path);
      if (it != stimulus_of_path.end()) return it->second;
      auto im = by_path.find(path);
      if (im == by_path.end())
        throw InputError(where(v) + ": image '" + path + "' is not in the session '" +
                         session->name + "'");
      const int c =
          intern(content_index, im->second->content, static_cast<int>(content_index.size()));
      if (c == static_cast<int>(d.contents.size())) d.contents.push_back(im->second->content);
      d.stimuli.push_back({path, im->second->id, im->second->content, im->second->algorithm,
                           im->second->parameters});
      return stimulus_of_path[path] = static_cast<int>(d.stimuli.size()) - 1;
    };
    for (const VoteRecord* v : test_votes) {
      if (v->session != session->name)
        throw InputError(where(*v) + ": a vote of session '" + v->session +
                         "', but the session file is '" + session->name + "'");
      auto t = test_of_pair.find(v->pair_id);
      if (t == test_of_pair.end())
        throw InputError(where(*v) + ": pair '" + v->pair_id + "' is not a test pair of session '" +
                         session->name + "'");
      const auto& expected = pair_images.at(v->pair_id);
      if (expected.first != v->image_a() || expected.second != v->image_b())
        throw InputError(where(*v) + ": pair '" + v->pair_id + "' shows '" + v->image_a() +
                         "' (A) and '" + v->image_b() + "' (B), but the session pairs '" +
                         expected.first + "' and '" + expected.second + "'");
      const auto key = std::make_pair(v->session, v->pair_id);
      if (!pair_index.count(key)) {
        PairInfo p;
        p.id = v->pair_id, p.test = t->second;
        p.a = stimulus(v->image_a(), *v), p.b = stimulus(v->image_b(), *v);
        p.content = content_index.at(d.stimuli[p.a].content);
        if (d.stimuli[p.b].content != d.stimuli[p.a].content)
          d.notes.push_back("pair '" + p.id + "' compares images of two contents ('" +
                            d.stimuli[p.a].content + "', '" + d.stimuli[p.b].content +
                            "'); it is counted under the first");
        pair_index[key] = static_cast<int>(d.pairs.size());
        d.pairs.push_back(p);
      }
    }
    // Only tests with votes; keep session order.
    std::vector<TestInfo> used;
    std::vector<int> remap(d.tests.size(), -1);
    for (const auto& p : d.pairs) remap[p.test] = 0;
    for (size_t t = 0; t < d.tests.size(); ++t)
      if (remap[t] == 0) remap[t] = static_cast<int>(used.size()), used.push_back(d.tests[t]);
    d.tests = used;
    for (auto& p : d.pairs) p.test = remap[p.test];
  } else {
    // Without a session: a test per `session` value, conditions by path.
    std::map<std::string, int> test_index;
    std::map<std::pair<int, std::string>, int> stimulus_index;
    for (const VoteRecord* v : test_votes) {
      const std::string name = v->session.empty() ? "votes" : v->session;
      const int t = intern(test_index, name, static_cast<int>(d.tests.size()));
      if (t == static_cast<int>(d.tests.size())) d.tests.push_back({name, name, {}, {}});
      const auto key = std::make_pair(v->session, v->pair_id);
      if (pair_index.count(key)) continue;
      auto stimulus = [&](const std::string& path) {
        const int s =
            intern(stimulus_index, std::make_pair(t, path), static_cast<int>(d.stimuli.size()));
        if (s == static_cast<int>(d.stimuli.size()))
          d.stimuli.push_back({path, stem(path), "", "", {}});
        return s;
      };
      PairInfo p;
      p.id = v->pair_id, p.test = t;
      p.a = stimulus(v->image_a()), p.b = stimulus(v->image_b());
      pair_index[key] = static_cast<int>(d.pairs.size());
      d.pairs.push_back(p);
    }
    // Contents: connected groups of compared images within each test.
    UnionFind uf{std::vector<int>(d.stimuli.size())};
    std::iota(uf.parent.begin(), uf.parent.end(), 0);
    for (const auto& p : d.pairs) uf.join(p.a, p.b);
    std::map<int, int> content_of_root;
    std::vector<std::vector<int>> members;
    for (size_t s = 0; s < d.stimuli.size(); ++s) {
      const int c =
          intern(content_of_root, uf.find(static_cast<int>(s)), static_cast<int>(members.size()));
      if (c == static_cast<int>(members.size())) members.emplace_back();
      members[c].push_back(static_cast<int>(s));
    }
    std::set<std::string> taken;
    for (size_t c = 0; c < members.size(); ++c) {
      std::vector<std::string> names;
      for (int s : members[c]) names.push_back(d.stimuli[s].label);
      std::string name = common_word_prefix(names);
      if (name.empty() || taken.count(name)) name = "content " + std::to_string(c + 1);
      taken.insert(name);
      d.contents.push_back(name);
      for (int s : members[c]) d.stimuli[s].content = name;
    }
    for (auto& p : d.pairs) p.content = content_of_root.at(uf.find(p.a));
    // Labels must tell the images of a content apart.
    for (size_t c = 0; c < members.size(); ++c) {
      std::set<std::string> labels;
      bool unique = true;
      for (int s : members[c]) unique &= labels.insert(d.stimuli[s].label).second;
      if (!unique)
        for (int s : members[c]) d.stimuli[s].label = d.stimuli[s].path;
    }
    d.notes.push_back(
        "no session file: image paths name the conditions, each votes 'session' value is a test, "
        "and contents are the connected groups of compared images");
  }
  for (size_t p = 0; p < d.pairs.size(); ++p) {
    TestInfo& t = d.tests[d.pairs[p].test];
    t.pairs.push_back(static_cast<int>(p));
    if (std::find(t.contents.begin(), t.contents.end(), d.pairs[p].content) == t.contents.end())
      t.contents.push_back(d.pairs[p].content);
  }
  for (const VoteRecord* v : test_votes) {
    const int participant =
        intern(participants, v->participant, static_cast<int>(d.participants.size()));
    if (participant == static_cast<int>(d.participants.size()))
      d.participants.push_back(v->participant);
    Judgement j;
    j.participant = participant;
    j.pair = pair_index.at({v->session, v->pair_id});
    j.order = v->order;
    j.score = v->score;
    j.normalized = v->normalized();
    j.rt_ms = v->rt_ms;
    d.judgements.push_back(j);
  }
  return d;
}

}  // namespace lf::analysis
