#pragma once
// Runs lfview in the background, for tests that kill it (crash safety).
#include <sys/types.h>

#include <string>
#include <vector>

namespace lftest {

struct Spawned {
  pid_t pid = -1;
  std::string out_path, err_path;  // its stdout and stderr, as files
};

// Starts `lfview ARGS...` with stdout and stderr in files under the scratch dir.
Spawned spawn_lfview(const std::vector<std::string>& args);
// Waits until the process's stdout contains `text` (true) or it exits or
// `limit_s` pass (false): a guard against hanging, not a timing assertion.
bool wait_for_output(const Spawned& s, const std::string& text, double limit_s = 120);
// Sends `signal` and reaps the process; returns its wait status.
int kill_and_reap(const Spawned& s, int signal);
std::string read_text(const std::string& path);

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
