#pragma once
// Starts processes for the tests: lfview in the background (for tests that
// kill it: crash safety), Xvfb; run_lfview (run_command.hpp) waits for one.
#include <sys/types.h>

#include <functional>
#include <string>
#include <vector>

#include "support/run_command.hpp"  // read_text

namespace lftest {

struct Spawned {
  pid_t pid = -1;
  std::string out_path, err_path;  // its stdout and stderr, as files
};

// Starts ARGV (argv[0] a path, no shell) with stdin from /dev/null, stdout and
// stderr into the files ("" for /dev/null), fd 3 into `fd3_path` when given,
// and the environment plus `env_extra`. The pid, or -1 when it did not start.
// With `err_fd` >= 0, stderr is that descriptor (a pipe) instead of err_path.
pid_t spawn_process(std::vector<std::string> argv, const std::string& out_path,
                    const std::string& err_path, const std::vector<std::string>& env_extra = {},
                    const std::string& fd3_path = "", int err_fd = -1);
// Starts `lfview ARGS...` with stdout and stderr in files under the scratch dir.
Spawned spawn_lfview(const std::vector<std::string>& args);
// Waits until the process's stdout contains `text` (true) or it exits or
// `limit_s` pass (false): a guard against hanging, not a timing assertion.
bool wait_for_output(const Spawned& s, const std::string& text, double limit_s = 120);
// Waits until `happened()` holds (true) or the process exits or `limit_s` pass
// (false): for events other than output (a file appears, a file grows).
bool wait_until(const Spawned& s, const std::function<bool()>& happened, double limit_s = 120);
// Sends `signal` and reaps the process; returns its wait status.
int kill_and_reap(const Spawned& s, int signal);

}  // namespace lftest

namespace lftest {

// An Xvfb server on a display it picks itself, for windowed smoke tests.
class VirtualDisplay {
 public:
  VirtualDisplay();  // display() is empty when Xvfb is missing or fails
  ~VirtualDisplay();
  const std::string& display() const { return display_; }

 private:
  pid_t pid_ = -1;
  std::string display_;
};

// spawn_lfview with extra environment variables ("NAME=value").
Spawned spawn_lfview_env(const std::vector<std::string>& args, const std::vector<std::string>& env);

}  // namespace lftest
