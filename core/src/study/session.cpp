#include "lfview/study/session.hpp"

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "lfview/util/error.hpp"
#include "lfview/util/json_reader.hpp"

namespace lf {

using nlohmann::json;

std::string order_name(PairOrder order) {
  return order == PairOrder::XY ? "XY" : "YX";
}

bool is_identifier(const std::string& s) {
  if (s.empty() || s.size() > 64) return false;
  for (unsigned char c : s)
    if (!(std::isalnum(c) || c == '_' || c == '-' || c == '.')) return false;
  return true;
}

const SessionImage& Session::image(const std::string& id) const {
  for (const auto& im : images)
    if (im.id == id) return im;
  throw std::out_of_range("no image '" + id + "' in " + source);
}

const SessionVersion* Session::find_version(int number) const {
  for (const auto& v : versions)
    if (v.number == number) return &v;
  return nullptr;
}

const SessionPair* Session::find_pair(const std::string& pair_id, const SessionTest** test) const {
  if (test) *test = nullptr;
  for (const auto& p : training)
    if (p.id == pair_id) return &p;
  for (const auto& t : tests)
    for (const auto& p : t.pairs)
      if (p.id == pair_id) {
        if (test) *test = &t;
        return &p;
      }
  return nullptr;
}

Session load_session(const std::string& path) {
  const json root = load_json_file(path, "session file");
  const std::filesystem::path dir = std::filesystem::path(path).parent_path();
  return parse_session(root, path, dir.string());
}

}  // namespace lf
