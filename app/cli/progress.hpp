#pragma once
// Progress on stderr for a command's long stages ("lfview synth: lenslet
// image 40%"), silenced by the command's -q. On a terminal the percentage is
// updated in place; otherwise (logs, tests) each stage is one line when it
// starts and the total time one line at the end.
#include <chrono>
#include <functional>
#include <mutex>
#include <string>

namespace lfapp {

class Progress {
 public:
  Progress(std::string command, bool quiet);
  // Starts a stage: "lfview synth: lenslet image 7104x5328".
  void stage(const std::string& what);
  // A done-share callback (0..1, from any thread) for the current stage.
  std::function<void(double)> share();
  // Ends the last stage: "lfview synth: done in 12.3 s".
  void done();

 private:
  void print_share(double share);

  std::string prefix_, stage_;
  bool quiet_, terminal_;
  int shown_percent_ = -1;
  std::mutex mutex_;
  std::chrono::steady_clock::time_point start_ = std::chrono::steady_clock::now();
};

}  // namespace lfapp
