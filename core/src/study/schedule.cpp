#include "lfview/study/schedule.hpp"

#include <algorithm>
#include <limits>
#include <set>

#include "lfview/util/error.hpp"

namespace lf {

uint64_t fnv1a64(const std::string& bytes) {
  uint64_t h = 14695981039346656037ull;
  for (unsigned char c : bytes) {
    h ^= c;
    h *= 1099511628211ull;
  }
  return h;
}

uint64_t splitmix64(uint64_t state) {
  uint64_t z = state + 0x9E3779B97F4A7C15ull;
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  return z ^ (z >> 31);
}

uint64_t participant_seed(uint64_t session_seed, const std::string& participant) {
  return splitmix64(session_seed ^ fnv1a64(participant));
}

Shuffler::Shuffler(uint64_t seed) : engine_(seed) {}

uint64_t Shuffler::uniform(uint64_t n) {
  // Reject the top 2^64 mod n values so that every residue is equally likely.
  const uint64_t reject_from =
      std::numeric_limits<uint64_t>::max() - (std::numeric_limits<uint64_t>::max() % n + 1) % n;
  // reject_from = 2^64 - (2^64 mod n) - 1 expressed without overflow; draw r <= reject_from.
  uint64_t r = engine_();
  while (r > reject_from) r = engine_();
  return r % n;
}

Trial make_trial(const Session& s, const SessionPair& pair, PairOrder order,
                 const std::string& test_id) {
  Trial t;
  t.test_id = test_id;
  t.pair_id = pair.id;
  t.order = order;
  const SessionImage& a = s.image(pair.a);
  const SessionImage& b = s.image(pair.b);
  t.left = order == PairOrder::XY ? &a : &b;
  t.right = order == PairOrder::XY ? &b : &a;
  return t;
}

namespace {

// One test's presentations in file order (each shown pair XY then YX).
std::vector<Trial> test_trials(const Session& s, const SessionTest& test,
                               const std::vector<std::string>& groups) {
  std::set<std::string> shown;
  for (const auto& g : groups)
    for (const auto& id : test.groups.at(g)) shown.insert(id);
  std::vector<Trial> out;
  for (const auto& pair : test.pairs) {
    if (!shown.count(pair.id)) continue;
    out.push_back(make_trial(s, pair, PairOrder::XY, test.id));
    out.push_back(make_trial(s, pair, PairOrder::YX, test.id));
  }
  return out;
}

}  // namespace

std::vector<Trial> build_schedule(const Session& s, int version, const std::string& participant) {
  const SessionVersion* v = s.find_version(version);
  if (!v) {
    std::string valid;
    for (const auto& x : s.versions)
      valid += (valid.empty() ? "" : ", ") + std::to_string(x.number);
    throw InputError("--version " + std::to_string(version) + ": " + s.source +
                     " has no such version (valid: " + valid + ")");
  }
  std::vector<Trial> schedule;
  for (const auto& pair : s.training)
    schedule.push_back(make_trial(s, pair, pair.training_order, ""));
  for (auto& t : schedule) t.training = true;

  Shuffler shuffler(participant_seed(s.seed, participant));
  std::vector<Trial> tests;
  if (s.design == Design::Adaptive) tests.resize(size_t(s.budget));
  for (auto& t : tests) t.pending = true;
  for (const auto& test : s.tests) {
    auto it = v->groups.find(test.id);
    if (it == v->groups.end() || s.design != Design::Full) continue;
    std::vector<Trial> trials = test_trials(s, test, it->second);
    if (s.presentation.order == OrderMode::ShuffleWithinTests) shuffler.shuffle(trials);
    tests.insert(tests.end(), trials.begin(), trials.end());
  }
  if (s.presentation.order == OrderMode::ShuffleAll) shuffler.shuffle(tests);
  schedule.insert(schedule.end(), tests.begin(), tests.end());

  int training = 0, test = 0;
  for (auto& t : schedule) {
    t.number = t.training ? ++training : ++test;
    t.label = std::to_string(t.number);
    if (t.training) t.label.insert(0, 1, 'T');
  }
  return schedule;
}

std::vector<std::pair<const SessionTest*, const SessionPair*>> version_pairs(const Session& s,
                                                                             int version) {
  std::vector<std::pair<const SessionTest*, const SessionPair*>> out;
  const SessionVersion* v = s.find_version(version);
  if (!v) return out;
  for (const auto& test : s.tests) {
    auto it = v->groups.find(test.id);
    if (it == v->groups.end()) continue;
    std::set<std::string> shown;
    for (const auto& g : it->second)
      for (const auto& id : test.groups.at(g)) shown.insert(id);
    for (const auto& pair : test.pairs)
      if (shown.count(pair.id)) out.push_back({&test, &pair});
  }
  return out;
}

}  // namespace lf
