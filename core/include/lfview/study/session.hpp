#pragma once
// The session file of a paired-comparison test (docs/session-format.md): the
// stimuli, their pairs, groups and versions (thesis 5.7, table 8) and how they
// are presented. Read by `lfview vote` and `lfview analyze`, written by
// `lfview batch`.
#include <cstdint>
#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

namespace lf {

inline constexpr int kSessionFormatVersion = 1;

// One stimulus: an image file and what made it.
struct SessionImage {
  std::string id;
  std::string path;           // as written in the file (shown in the votes file)
  std::string resolved_path;  // relative paths resolved against the session's folder
  std::string content;
  std::string algorithm;
  nlohmann::json parameters = nlohmann::json::object();  // name -> value
};

enum class PairOrder { XY, YX };  // XY: image a on the left
std::string order_name(PairOrder order);

struct SessionPair {
  std::string id;
  std::string a, b;                          // image ids
  PairOrder training_order = PairOrder::XY;  // training pairs only
};

struct SessionTest {
  std::string id, title;
  std::vector<SessionPair> pairs;
  std::map<std::string, std::vector<std::string>> groups;  // name -> pair ids
};

struct SessionVersion {
  int number = 1;
  std::map<std::string, std::vector<std::string>> groups;  // test id -> group names
};

enum class OrderMode { ShuffleWithinTests, ShuffleAll, Fixed };

struct Presentation {
  int image_height = 720;
  int interstitial_ms = 500;
  OrderMode order = OrderMode::ShuffleWithinTests;
  int gap_px = 16;      // mid-gray between the two images (at 1080 lines; scaled with the screen)
  int min_view_ms = 0;  // Vote is inactive until the pair has been shown this long
  std::optional<int>
      default_score;  // pre-selected level; none (the default): the participant must choose
};

// "full": every pair of the version in both orders (the thesis); "adaptive":
// `budget` test trials per participant, each pair chosen when it is due from
// all votes so far (docs/adaptive.md).
enum class Design { Full, Adaptive };

struct Session {
  std::string source;  // the file it was read from (for messages)
  std::string name;
  uint64_t seed = 0;
  Design design = Design::Full;
  int budget = 0;  // adaptive: test trials per participant
  Presentation presentation;
  std::vector<SessionImage> images;
  std::vector<SessionPair> training;
  std::vector<SessionTest> tests;
  std::vector<SessionVersion> versions;  // never empty after parsing

  const SessionImage& image(const std::string& id) const;  // throws std::out_of_range
  const SessionVersion* find_version(int number) const;
  // The pair with this id (training or test) and its test (nullptr for training).
  const SessionPair* find_pair(const std::string& pair_id,
                               const SessionTest** test = nullptr) const;
};

// Parses and checks a session; `source` names it in messages and `base_dir`
// resolves relative image paths. Throws InputError "SOURCE: PLACE: problem".
Session parse_session(const nlohmann::json& json, const std::string& source,
                      const std::string& base_dir);
class JsonPlace;
// A "presentation" object (docs/session-format.md): also how batch checks a
// plan's, so that batch refuses what vote would refuse.
Presentation parse_presentation(const JsonPlace& place);
// Reads a session file (JSON syntax errors name the line and column).
Session load_session(const std::string& path);

// Identifiers in sessions and votes files: 1..64 of [A-Za-z0-9_.-].
bool is_identifier(const std::string& s);

}  // namespace lf
