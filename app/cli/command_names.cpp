#include "cli/command_names.hpp"

#include <algorithm>
#include <regex>

namespace lfapp {
namespace {

size_t edit_distance(const std::string& a, const std::string& b) {
  std::vector<size_t> row(b.size() + 1);
  for (size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (size_t i = 1; i <= a.size(); ++i) {
    size_t diagonal = row[0];
    row[0] = i;
    for (size_t j = 1; j <= b.size(); ++j) {
      const size_t up = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (a[i - 1] == b[j - 1] ? 0 : 1)});
      diagonal = up;
    }
  }
  return row[b.size()];
}

bool is_command(const std::string& word, const std::vector<std::string>& commands) {
  return std::find(commands.begin(), commands.end(), word) != commands.end();
}

}  // namespace

std::string command_in(int argc, char** argv, const std::vector<std::string>& commands) {
  for (int i = 1; i < argc; ++i)
    if (is_command(argv[i], commands)) return argv[i];
  return "";
}

std::string unknown_command_message(int argc, char** argv,
                                    const std::vector<std::string>& commands) {
  if (argc < 2) return "";
  const std::string word = argv[1];
  if (word.empty() || word[0] == '-' || is_command(word, commands)) return "";
  std::string nearest;
  size_t best = std::string::npos;
  for (const std::string& c : commands) {
    const size_t d = edit_distance(word, c);
    if (d < best) best = d, nearest = c;
  }
  // Close enough to be a typo: at most 2 edits, or a prefix ("rend").
  if (best <= 2 || (word.size() >= 3 && nearest.rfind(word, 0) == 0))
    return "unknown command '" + word + "'; did you mean '" + nearest + "'?";
  std::string list;
  for (const std::string& c : commands) list += (list.empty() ? "" : ", ") + c;
  return "unknown command '" + word + "'; the commands are " + list + " (see --help)";
}

std::string without_library_tag(std::string message) {
  static const std::regex tag(R"(\[json\.exception\.[a-z_]+\.[0-9]+\] ?)");
  return std::regex_replace(message, tag, "");
}

std::string without_prefix(std::string message) {
  static const std::regex prefix(R"(^(lfview( [a-z]+)?: )+)");
  return std::regex_replace(message, prefix, "");
}

}  // namespace lfapp
