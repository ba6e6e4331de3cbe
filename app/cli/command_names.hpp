#pragma once
// The command line's conventions around the commands themselves: which
// command a message belongs to, and the nearest command to a mistyped one.
#include <string>
#include <vector>

namespace lfapp {

// The command that argv names ("render"), or "" when there is none.
std::string command_in(int argc, char** argv, const std::vector<std::string>& commands);

// When argv[1] is neither an option nor a command: "unknown command 'rendr';
// did you mean 'render'?" (or the list of commands when none is close).
// Empty when argv[1] is fine.
std::string unknown_command_message(int argc, char** argv,
                                    const std::vector<std::string>& commands);

// A message without a library's bracketed tag ("[json.exception.parse_error.101] parse
// error at line 1" -> "parse error at line 1"), wherever the tag sits.
std::string without_library_tag(std::string message);

// A message without the "lfview: " or "lfview vote: " it may already carry
// (main() adds the one prefix).
std::string without_prefix(std::string message);

}  // namespace lfapp
