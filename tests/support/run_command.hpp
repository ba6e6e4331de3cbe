#pragma once
// Runs the lfview binary (or any command) and captures what it said, for the
// end-to-end tests of the CLI's exit codes and messages.
#include <string>
#include <vector>

namespace lftest {

struct CommandResult {
  int exit_code = -1;
  std::string out, err;
};

// Runs `lfview ARGS...` (no shell: arguments are passed as they are).
CommandResult run_lfview(const std::vector<std::string>& args);

// The same with stderr read through a pipe: for runs that limit the size of
// the files they write (a vote script's fsize-limit), which a stderr file
// would be cut at too.
CommandResult run_lfview_stderr_piped(const std::vector<std::string>& args);

// Runs `lfview ARGS...` expecting bad input: checks (doctest CHECKs, with the
// command line and stderr as context) exit status 2 and exactly one line on
// stderr, and returns the result for the message's own checks.
CommandResult run_lfview_expecting_one_line_error(const std::vector<std::string>& args);

// A fresh, empty scratch directory for one test, under the build tree.
std::string scratch_dir(const std::string& name);

// A whole file's bytes ("" when it cannot be read).
std::string read_text(const std::string& path);

// Writes a whole file (truncating it).
void write_text(const std::string& path, const std::string& text);

// The names of the entries of a directory, sorted.
std::vector<std::string> names_in(const std::string& dir);

// Path to a file in ../shared (the real data), and whether it exists.
std::string shared_path(const std::string& relative);

}  // namespace lftest
