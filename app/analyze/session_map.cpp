// Reads the parts of a session file that the analysis needs. The voting
// mode's own parser checks the whole format; this reader only relies on the
// keys documented in docs/session-format.md (images[], training[], tests[]).
#include "analyze/session_map.hpp"

#include <nlohmann/json.hpp>

#include "lfview/util/csv.hpp"
#include "lfview/util/error.hpp"
#include "lfview/util/json_reader.hpp"

namespace lfapp {
namespace {

using nlohmann::json;

const json& member(const json& j, const std::string& key, const std::string& where,
                   const std::string& file) {
  if (!j.is_object() || !j.contains(key))
    throw lf::InputError(file + ": " + where + ": missing '" + key + "'");
  return j.at(key);
}

std::string string_at(const json& j, const std::string& key, const std::string& where,
                      const std::string& file) {
  const json& v = member(j, key, where, file);
  if (!v.is_string()) throw lf::InputError(file + ": " + where + "." + key + ": must be a string");
  return v.get<std::string>();
}

std::string value_text(const json& v) {
  return v.is_string() ? v.get<std::string>() : v.dump();
}

}  // namespace

lf::analysis::SessionMap read_session_map(const std::string& path) {
  const json j = lf::load_json_file(path, "session file");
  lf::analysis::SessionMap s;
  s.name = string_at(j, "name", "session", path);
  std::map<std::string, std::string> path_of;
  const json& images = member(j, "images", "session", path);
  if (!images.is_array()) throw lf::InputError(path + ": images: must be an array");
  for (size_t i = 0; i < images.size(); ++i) {
    const std::string where = "images[" + std::to_string(i) + "]";
    lf::analysis::SessionMap::Image im;
    im.id = string_at(images[i], "id", where, path);
    im.path = string_at(images[i], "path", where, path);
    im.content = string_at(images[i], "content", where, path);
    im.algorithm = string_at(images[i], "algorithm", where, path);
    if (images[i].contains("parameters")) {
      const json& p = images[i].at("parameters");
      if (!p.is_object())
        throw lf::InputError(path + ": " + where + ".parameters: must be an object");
      for (auto it = p.begin(); it != p.end(); ++it)
        im.parameters.push_back({it.key(), value_text(it.value())});
    }
    if (!path_of.emplace(im.id, im.path).second)
      throw lf::InputError(path + ": " + where + ".id: '" + im.id + "' is used twice");
    s.images.push_back(im);
  }
  auto pair_images = [&](const json& p, const std::string& where) {
    const std::string a = string_at(p, "a", where, path), b = string_at(p, "b", where, path);
    if (!path_of.count(a)) throw lf::InputError(path + ": " + where + ".a: no image '" + a + "'");
    if (!path_of.count(b)) throw lf::InputError(path + ": " + where + ".b: no image '" + b + "'");
    return std::make_pair(path_of[a], path_of[b]);
  };
  if (j.contains("training") && !j.at("training").is_array())
    throw lf::InputError(path + ": training: must be an array");
  if (j.contains("training"))
    for (size_t i = 0; i < j.at("training").size(); ++i)
      s.training_pair_ids.push_back(
          string_at(j.at("training")[i], "id", "training[" + std::to_string(i) + "]", path));
  const json& tests = member(j, "tests", "session", path);
  if (!tests.is_array() || tests.empty())
    throw lf::InputError(path + ": tests: must be a non-empty array");
  for (size_t t = 0; t < tests.size(); ++t) {
    const std::string where = "tests[" + std::to_string(t) + "]";
    lf::analysis::SessionMap::Test test;
    test.id = string_at(tests[t], "id", where, path);
    test.title = tests[t].contains("title") && tests[t].at("title").is_string()
                     ? tests[t].at("title").get<std::string>()
                     : test.id;
    const json& pairs = member(tests[t], "pairs", where, path);
    if (!pairs.is_array()) throw lf::InputError(path + ": " + where + ".pairs: must be an array");
    for (size_t p = 0; p < pairs.size(); ++p) {
      const std::string pw = where + ".pairs[" + std::to_string(p) + "]";
      const std::string id = string_at(pairs[p], "id", pw, path);
      test.pair_ids.push_back(id);
      s.pairs.push_back({id, pair_images(pairs[p], pw)});
    }
    s.tests.push_back(test);
  }
  return s;
}

}  // namespace lfapp
