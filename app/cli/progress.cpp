#include "cli/progress.hpp"

#include <unistd.h>

#include <cstdio>

namespace lfapp {

Progress::Progress(std::string command, bool quiet)
    : prefix_("lfview " + std::move(command) + ": "),
      quiet_(quiet),
      terminal_(::isatty(STDERR_FILENO) != 0) {}

void Progress::stage(const std::string& what) {
  if (quiet_) return;
  std::lock_guard<std::mutex> lock(mutex_);
  if (terminal_ && !stage_.empty()) std::fputc('\n', stderr);
  stage_ = what;
  shown_percent_ = -1;
  std::fprintf(stderr, "%s%s%s", prefix_.c_str(), what.c_str(), terminal_ ? "" : "\n");
  std::fflush(stderr);
}

std::function<void(double)> Progress::share() {
  if (quiet_ || !terminal_) return {};
  return [this](double s) { print_share(s); };
}

void Progress::print_share(double share) {
  std::lock_guard<std::mutex> lock(mutex_);
  const int percent = int(share * 100);
  if (percent == shown_percent_) return;
  shown_percent_ = percent;
  std::fprintf(stderr, "\r%s%s %d%%", prefix_.c_str(), stage_.c_str(), percent);
  std::fflush(stderr);
}

void Progress::done() {
  if (quiet_) return;
  std::lock_guard<std::mutex> lock(mutex_);
  const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  std::fprintf(stderr, "%s%sdone in %.1f s\n", terminal_ && !stage_.empty() ? "\n" : "",
               prefix_.c_str(), s);
  stage_.clear();
}

}  // namespace lfapp
