// Parsing and checking a session file's JSON (docs/session-format.md).
#include <algorithm>
#include <filesystem>
#include <set>

#include "lfview/study/session.hpp"
#include "lfview/util/error.hpp"
#include "lfview/util/json_reader.hpp"

namespace lf {

using nlohmann::json;

namespace {

std::string identifier(const JsonPlace& place) {
  const std::string s = *place.string();
  if (!is_identifier(s))
    place.fail("\"" + s + "\" is not an identifier (1 to 64 letters, digits, '_', '-' or '.')");
  return s;
}

// Paths go unquoted into the votes CSV, so they may not hold CSV syntax.
std::string image_path(const JsonPlace& place) {
  const std::string s = *place.string();
  if (s.empty()) place.fail("the path is empty");
  if (s.find_first_of(",\"\r\n") != std::string::npos)
    place.fail("\"" + s +
               "\" contains a comma, quote or line break, which the votes CSV cannot hold");
  return s;
}

void check_parameter(const JsonPlace& place) {
  const json& v = place.value();
  bool ok = v.is_number() || v.is_string() || v.is_boolean();
  if (v.is_array()) {
    ok = true;
    for (const auto& e : v) ok = ok && e.is_number();
  }
  if (!ok)
    place.fail("a parameter must be a number, string, boolean or array of numbers, got " +
               place.got());
}

}  // namespace

// Also checks a plan's presentation (batch), so every check here must work on
// collected problems too: a bad value is reported and the default kept.
Presentation parse_presentation(const JsonPlace& place) {
  Presentation p;
  place.object(
      {"image_height", "interstitial_ms", "order", "gap_px", "min_view_ms", "default_score"});
  if (auto v = place.member("image_height").integer(16, 16384)) p.image_height = int(*v);
  if (auto v = place.member("interstitial_ms").integer(0, 10000)) p.interstitial_ms = int(*v);
  if (auto v = place.member("gap_px").integer(0, 512)) p.gap_px = int(*v);
  if (auto v = place.member("min_view_ms").integer(0, 60000)) p.min_view_ms = int(*v);
  if (auto v = place.member("default_score").integer(-3, 3)) p.default_score = int(*v);
  if (auto o = place.member("order").string()) {
    if (*o == "shuffle-within-tests")
      p.order = OrderMode::ShuffleWithinTests;
    else if (*o == "shuffle-all")
      p.order = OrderMode::ShuffleAll;
    else if (*o == "fixed")
      p.order = OrderMode::Fixed;
    else
      place["order"].fail("\"" + *o +
                          "\" is not an order (valid: shuffle-within-tests, shuffle-all, fixed)");
  }
  return p;
}

namespace {

SessionImage parse_image(const JsonPlace& place, const std::string& base_dir) {
  place.object({"id", "path", "content", "algorithm", "parameters"});
  SessionImage im;
  im.id = identifier(place["id"]);
  im.path = image_path(place["path"]);
  const std::filesystem::path p(im.path);
  im.resolved_path = p.is_absolute() || base_dir.empty()
                         ? im.path
                         : (std::filesystem::path(base_dir) / p).string();
  im.content = identifier(place["content"]);
  im.algorithm = identifier(place["algorithm"]);
  // Parameters are free-form (any key); only their values are checked.
  if (place.has("parameters")) {
    const JsonPlace params = place["parameters"];
    if (!params.value().is_object()) params.fail("expected an object, got " + params.got());
    for (auto it = params.value().begin(); it != params.value().end(); ++it)
      check_parameter(params.member(it.key()));
    im.parameters = params.value();
  }
  return im;
}

}  // namespace

namespace {

class SessionParser {
 public:
  SessionParser(const std::string& source, const std::string& base_dir)
      : source_(source), base_dir_(base_dir) {}

  Session parse(const json& root_json) {
    JsonProblems problems(source_);
    const JsonPlace root(root_json, problems);
    root.object({"lfview_session", "name", "seed", "design", "budget", "presentation", "images",
                 "training", "tests", "versions"});
    const int64_t format = *root["lfview_session"].integer(1, 1000000);
    if (format != kSessionFormatVersion)
      root["lfview_session"].fail("format version " + std::to_string(format) +
                                  " is not supported (this lfview reads " +
                                  std::to_string(kSessionFormatVersion) + ")");
    Session s;
    s.source = source_;
    s.name = identifier(root["name"]);
    s.seed = *root["seed"].unsigned_integer();
    if (root.has("presentation")) s.presentation = parse_presentation(root["presentation"]);
    if (auto d = root.member("design").string()) {
      if (*d == "adaptive")
        s.design = Design::Adaptive;
      else if (*d != "full")
        root["design"].fail("\"" + *d + "\" is not a design (valid: full, adaptive)");
    }
    if (s.design == Design::Adaptive) {
      if (!root.has("budget"))
        root.fail("missing \"budget\": the adaptive design needs the test trials per participant");
      s.budget = int(*root["budget"].integer(1, 100000));
    } else if (root.has("budget")) {
      root["budget"].fail("a budget belongs to \"design\": \"adaptive\"");
    }

    const JsonPlace images = root["images"];
    for (size_t i = 0; i < images.array(1).value_or(0); ++i) {
      SessionImage im = parse_image(images[i], base_dir_);
      if (!image_ids_.insert(im.id).second)
        images[i]["id"].fail("image id \"" + im.id + "\" is used twice");
      s.images.push_back(std::move(im));
    }
    session_ = &s;
    if (root.has("training")) {
      const JsonPlace training = root["training"];
      for (size_t i = 0; i < training.array().value_or(0); ++i)
        s.training.push_back(parse_pair(training[i], true));
    }
    const JsonPlace tests = root["tests"];
    std::set<std::string> test_ids;
    for (size_t i = 0; i < tests.array(1).value_or(0); ++i) {
      SessionTest t = parse_test(tests[i]);
      if (!test_ids.insert(t.id).second)
        tests[i]["id"].fail("test id \"" + t.id + "\" is used twice");
      s.tests.push_back(std::move(t));
    }
    if (root.has("versions")) {
      const JsonPlace versions = root["versions"];
      for (size_t i = 0; i < versions.array(1).value_or(0); ++i) {
        SessionVersion v = parse_version(versions[i], s);
        if (s.find_version(v.number))
          versions[i]["version"].fail("version " + std::to_string(v.number) + " is defined twice");
        s.versions.push_back(std::move(v));
      }
    } else {
      SessionVersion all;
      for (const auto& t : s.tests)
        for (const auto& [group, pairs] : t.groups) all.groups[t.id].push_back(group);
      s.versions.push_back(all);
    }
    return s;
  }

 private:
  SessionPair parse_pair(const JsonPlace& place, bool training) {
    if (training)
      place.object({"id", "a", "b", "order"});
    else
      place.object({"id", "a", "b"});
    SessionPair p;
    p.id = identifier(place["id"]);
    if (!pair_ids_.insert(p.id).second) place["id"].fail("pair id \"" + p.id + "\" is used twice");
    p.a = image_ref(place["a"]);
    p.b = image_ref(place["b"]);
    if (p.a == p.b) place["b"].fail("a pair needs two different images, both are \"" + p.a + "\"");
    const SessionImage& a = session_->image(p.a);
    const SessionImage& b = session_->image(p.b);
    if (a.content != b.content)
      place.fail("images \"" + a.id + "\" (content " + a.content + ") and \"" + b.id +
                 "\" (content " + b.content +
                 ") show different contents; a pair compares two renderings of one content");
    if (training && place.has("order")) {
      const std::string o = *place["order"].string();
      if (o != "XY" && o != "YX")
        place["order"].fail("\"" + o + "\" is not an order (valid: XY, YX)");
      p.training_order = o == "XY" ? PairOrder::XY : PairOrder::YX;
    }
    return p;
  }

  std::string image_ref(const JsonPlace& place) {
    const std::string id = *place.string();
    if (!image_ids_.count(id)) place.fail("unknown image \"" + id + "\" (not in images[])");
    return id;
  }

  SessionTest parse_test(const JsonPlace& place) {
    place.object({"id", "title", "pairs", "groups"});
    SessionTest t;
    t.id = identifier(place["id"]);
    if (place.has("title")) t.title = *place["title"].string();
    const JsonPlace pairs = place["pairs"];
    std::set<std::string> own;
    for (size_t i = 0; i < pairs.array(1).value_or(0); ++i) {
      t.pairs.push_back(parse_pair(pairs[i], false));
      own.insert(t.pairs.back().id);
    }
    if (!place.has("groups")) {
      for (const auto& p : t.pairs) t.groups["A"].push_back(p.id);
      return t;
    }
    const JsonPlace groups = place["groups"];
    if (!groups.value().is_object() || groups.value().empty())
      groups.fail("expected an object of groups (name -> pair ids)");
    std::set<std::string> grouped;
    for (auto it = groups.value().begin(); it != groups.value().end(); ++it) {
      const JsonPlace g = groups.member(it.key());
      if (!is_identifier(it.key())) g.fail("\"" + it.key() + "\" is not an identifier");
      std::set<std::string> seen;
      for (size_t i = 0; i < g.array(1).value_or(0); ++i) {
        const std::string id = *g[i].string();
        if (!own.count(id)) g[i].fail("\"" + id + "\" is not a pair of test \"" + t.id + "\"");
        if (!seen.insert(id).second) g[i].fail("pair \"" + id + "\" is listed twice in this group");
        grouped.insert(id);
        t.groups[it.key()].push_back(id);
      }
    }
    for (const auto& p : t.pairs)
      if (!grouped.count(p.id))
        groups.fail("pair \"" + p.id + "\" is in no group, so no version would show it");
    return t;
  }

  static SessionVersion parse_version(const JsonPlace& place, const Session& s) {
    place.object({"version", "groups"});
    SessionVersion v;
    v.number = int(*place["version"].integer(1, 1000000));
    const JsonPlace groups = place["groups"];
    if (!groups.value().is_object() || groups.value().empty())
      groups.fail("expected an object: test id -> group name or list of group names");
    for (auto it = groups.value().begin(); it != groups.value().end(); ++it) {
      const JsonPlace g = groups.member(it.key());
      const SessionTest* test = nullptr;
      for (const auto& t : s.tests)
        if (t.id == it.key()) test = &t;
      if (!test) g.fail("unknown test \"" + it.key() + "\"");
      std::vector<std::string> names;
      if (g.value().is_string())
        names.push_back(*g.string());
      else
        for (size_t i = 0; i < g.array(1).value_or(0); ++i) names.push_back(*g[i].string());
      for (const auto& n : names) {
        if (!test->groups.count(n)) {
          std::string valid;
          for (const auto& [name, pairs] : test->groups)
            valid += (valid.empty() ? "" : ", ") + name;
          g.fail("test \"" + test->id + "\" has no group \"" + n + "\" (valid: " + valid + ")");
        }
        auto& list = v.groups[test->id];
        if (std::find(list.begin(), list.end(), n) != list.end())
          g.fail("group \"" + n + "\" is named twice");
        list.push_back(n);
      }
    }
    return v;
  }

  std::string source_, base_dir_;
  const Session* session_ = nullptr;
  std::set<std::string> image_ids_, pair_ids_;
};

}  // namespace

Session parse_session(const json& root, const std::string& source, const std::string& base_dir) {
  return SessionParser(source, base_dir).parse(root);
}

}  // namespace lf
