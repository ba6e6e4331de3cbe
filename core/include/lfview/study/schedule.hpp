#pragma once
// The presentation schedule of one participant: which pair in which order at
// each trial, shuffled from the session's seed (docs/session-format.md,
// "The shuffle"). Pure and deterministic: the same session, version and
// participant always give the same schedule, which is how resuming works.
#include <cstdint>
#include <random>
#include <string>
#include <vector>

#include "lfview/study/session.hpp"

namespace lf {

struct Trial {
  bool training = false;
  int number = 0;       // 1-based, counted separately for training and test trials
  std::string label;    // votes-file `trial`: "3", or "T1" for training
  std::string test_id;  // empty for training
  std::string pair_id;
  PairOrder order = PairOrder::XY;
  const SessionImage* left = nullptr;  // point into the Session
  const SessionImage* right = nullptr;
  // Adaptive design: the pair is chosen only when it is due (AdaptiveChooser);
  // until then only number and label are set.
  bool pending = false;
};

// 64-bit FNV-1a and one SplitMix64 step, as documented.
uint64_t fnv1a64(const std::string& bytes);
uint64_t splitmix64(uint64_t state);
// The seed of participant P's shuffle: splitmix64(session seed XOR fnv1a64(P)).
uint64_t participant_seed(uint64_t session_seed, const std::string& participant);

// Fisher-Yates with a std::mt19937_64 and rejection sampling, so the result is
// the same with every standard library (std::shuffle's is not specified).
class Shuffler {
 public:
  explicit Shuffler(uint64_t seed);
  uint64_t uniform(uint64_t n);  // uniform in 0..n-1, n >= 1
  template <class T>
  void shuffle(std::vector<T>& items) {
    for (size_t i = items.size(); i-- > 1;) std::swap(items[i], items[size_t(uniform(i + 1))]);
  }

 private:
  std::mt19937_64 engine_;
};

// Training trials first (file order), then the test trials of `version`
// (adaptive design: `budget` pending trials). Throws InputError when the
// version does not exist.
std::vector<Trial> build_schedule(const Session& session, int version,
                                  const std::string& participant);

// The test pairs a version shows (with their test), in file order.
std::vector<std::pair<const SessionTest*, const SessionPair*>> version_pairs(const Session& session,
                                                                             int version);
// A trial of `pair` in `order` (left and right pointing into `session`).
Trial make_trial(const Session& session, const SessionPair& pair, PairOrder order,
                 const std::string& test_id);

}  // namespace lf
