#include "gl/key_names.hpp"

#define GLFW_INCLUDE_NONE  // key codes only
#include <GLFW/glfw3.h>

#include <algorithm>
#include <cctype>
#include <map>

namespace lfgl {

namespace {

std::string lower(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(),
                 [](unsigned char c) { return char(std::tolower(c)); });
  return s;
}

// Named keys (lower case); letters, digits and F1-F12 follow a rule below.
const std::map<std::string, int>& named_keys() {
  static const std::map<std::string, int> keys = {
      {"enter", GLFW_KEY_ENTER},    {"kpenter", GLFW_KEY_KP_ENTER},
      {"escape", GLFW_KEY_ESCAPE},  {"space", GLFW_KEY_SPACE},
      {"tab", GLFW_KEY_TAB},        {"left", GLFW_KEY_LEFT},
      {"right", GLFW_KEY_RIGHT},    {"up", GLFW_KEY_UP},
      {"down", GLFW_KEY_DOWN},      {"plus", GLFW_KEY_EQUAL},  // '+' shares the '=' key
      {"minus", GLFW_KEY_MINUS},    {"[", GLFW_KEY_LEFT_BRACKET},
      {"]", GLFW_KEY_RIGHT_BRACKET}};
  return keys;
}

std::optional<int> key_code(const std::string& name) {
  if (auto it = named_keys().find(name); it != named_keys().end()) return it->second;
  if (name.size() == 1 && std::isdigit(static_cast<unsigned char>(name[0])))
    return GLFW_KEY_0 + (name[0] - '0');
  if (name.size() == 1 && name[0] >= 'a' && name[0] <= 'z') return GLFW_KEY_A + (name[0] - 'a');
  if (name.size() >= 2 && name.size() <= 3 && name[0] == 'f' &&
      std::all_of(name.begin() + 1, name.end(), [](unsigned char c) { return std::isdigit(c); })) {
    const int n = std::stoi(name.substr(1));
    if (n >= 1 && n <= 12 && name[1] != '0') return GLFW_KEY_F1 + n - 1;
  }
  return std::nullopt;
}

}  // namespace

std::optional<KeyChord> parse_key_chord(const std::string& name) {
  KeyChord chord;
  std::string rest = lower(name);
  // A '+' at the end is part of no modifier ("ctrl++" is not a name: use plus).
  for (size_t plus; (plus = rest.find('+')) != std::string::npos && plus + 1 < rest.size();) {
    const std::string mod = rest.substr(0, plus);
    if (mod == "ctrl")
      chord.ctrl = true;
    else if (mod == "shift")
      chord.shift = true;
    else if (mod == "alt")
      chord.alt = true;
    else
      return std::nullopt;
    rest = rest.substr(plus + 1);
  }
  const std::optional<int> key = key_code(rest);
  if (!key) return std::nullopt;
  chord.key = *key;
  return chord;
}

}  // namespace lfgl
