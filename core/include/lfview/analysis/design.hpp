#pragma once
// What was compared: stimuli (with content, algorithm and parameters when a
// session file tells them), pairs and tests, and the participants'
// judgements of each presentation (pair x order). Built from the votes alone
// (image paths name the conditions, each votes `session` value is a test,
// contents are the connected groups of compared images) or with the
// session's description of every image.
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "lfview/analysis/votes.hpp"

namespace lf::analysis {

// What a session file says about the stimuli (filled by the app from the
// session format of the voting mode).
struct SessionMap {
  struct Image {
    std::string path;  // as written in the votes file
    std::string id, content, algorithm;
    std::vector<std::pair<std::string, std::string>> parameters;  // in file order, values as text
  };
  struct Test {
    std::string id, title;
    std::vector<std::string> pair_ids;
  };
  std::string name;
  std::vector<Image> images;
  std::vector<Test> tests;
  std::vector<std::pair<std::string, std::pair<std::string, std::string>>>
      pairs;  // id -> (A path, B path)
  std::vector<std::string> training_pair_ids;
};

struct Stimulus {
  std::string path, label, content, algorithm;  // algorithm empty without a session
  std::vector<std::pair<std::string, std::string>> parameters;
};

struct PairInfo {
  std::string id;
  int test = 0, content = 0;
  int a = 0, b = 0;  // stimulus indices; A is the left image of the XY order
};

struct TestInfo {
  std::string id, title;
  std::vector<int> pairs;     // indices into Design::pairs, in order of appearance
  std::vector<int> contents;  // indices into Design::contents
};

struct Judgement {
  int participant = 0, pair = 0;
  Order order = Order::XY;
  int score = 0;       // as voted (right against left)
  int normalized = 0;  // > 0 favours B
  long long rt_ms = 0;
};

struct Dataset {
  std::vector<Stimulus> stimuli;
  std::vector<std::string> contents;
  std::vector<PairInfo> pairs;
  std::vector<TestInfo> tests;
  std::vector<std::string> participants;
  std::vector<Judgement> judgements;
  bool from_session = false;
  int training_votes = 0;          // rows skipped as training
  std::vector<std::string> notes;  // what the reader had to assume

  bool has_algorithms() const { return from_session; }
  // Swapped copy: every pair's A and B exchanged (scores as voted stay,
  // orders flip): normalised scores change sign. For property tests.
  Dataset swapped() const;
};

// Throws lf::InputError when the votes contain no test votes, or when a vote
// names an image or pair the session does not know.
Dataset build_dataset(const std::vector<VoteRecord>& votes, const SessionMap* session);

}  // namespace lf::analysis
