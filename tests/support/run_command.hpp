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

// A fresh, empty scratch directory for one test, under the build tree.
std::string scratch_dir(const std::string& name);

// A whole file's bytes ("" when it cannot be read).
std::string read_text(const std::string& path);

// Writes a whole file (truncating it).
void write_text(const std::string& path, const std::string& text);

// Path to a file in ../shared (the real data), and whether it exists.
std::string shared_path(const std::string& relative);

}  // namespace lftest
