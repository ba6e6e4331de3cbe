#include "cli/help_formatter.hpp"

#include <cctype>

namespace lfapp {
namespace {

// A label CLI11 makes up from the C++ type (TEXT, INT, FLOAT, ...); a name
// the project gave (FILE, N, P|PxQ, X,Y, 0..12) is kept.
bool parser_label(const std::string& word) {
  for (const char* t : {"TEXT", "INT", "UINT", "FLOAT", "BOOLEAN", "CHAR", "ENUM"})
    if (word == t) return true;
  return !word.empty() && word.front() == '[';  // tuples: [FLOAT,FLOAT]
}

}  // namespace

std::string HelpFormatter::make_option_opts(const CLI::Option* opt) const {
  if (!opt->get_option_text().empty()) return " " + opt->get_option_text();
  if (!opt->nonpositional() || opt->get_items_expected_max() == 0) return "";  // its name, a flag
  // A validator appends its own part (":{8,16}") to any name: dropped.
  std::string name = opt->get_type_name();
  name = name.substr(0, name.find(':'));
  if (name.empty() || parser_label(name)) name = "VALUE";
  const bool repeated = opt->get_expected_max() == CLI::detail::expected_max_vector_size;
  return " " + name + (repeated ? " ..." : "");
}

}  // namespace lfapp
