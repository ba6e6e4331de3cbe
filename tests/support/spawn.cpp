#include "support/spawn.hpp"

#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <thread>

extern char** environ;

namespace lftest {

std::string read_text(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

Spawned spawn_lfview(const std::vector<std::string>& args) {
  static int counter = 0;
  std::filesystem::create_directories(LFVIEW_SCRATCH_DIR);
  Spawned s;
  const std::string base = std::string(LFVIEW_SCRATCH_DIR) + "/spawn-" + std::to_string(getpid()) + "-" +
                           std::to_string(counter++);
  s.out_path = base + ".out";
  s.err_path = base + ".err";
  std::vector<std::string> argv_s = {LFVIEW_BINARY};
  argv_s.insert(argv_s.end(), args.begin(), args.end());
  std::vector<char*> argv;
  for (auto& a : argv_s) argv.push_back(a.data());
  argv.push_back(nullptr);
  posix_spawn_file_actions_t fa;
  posix_spawn_file_actions_init(&fa);
  posix_spawn_file_actions_addopen(&fa, 0, "/dev/null", O_RDONLY, 0);
  posix_spawn_file_actions_addopen(&fa, 1, s.out_path.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_addopen(&fa, 2, s.err_path.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  if (posix_spawn(&s.pid, argv[0], &fa, nullptr, argv.data(), environ) != 0) s.pid = -1;
  posix_spawn_file_actions_destroy(&fa);
  return s;
}

bool wait_for_output(const Spawned& s, const std::string& text, double limit_s) {
  const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(limit_s);
  while (std::chrono::steady_clock::now() < end) {
    if (read_text(s.out_path).find(text) != std::string::npos) return true;
    int status = 0;
    if (waitpid(s.pid, &status, WNOHANG) == s.pid) return read_text(s.out_path).find(text) != std::string::npos;
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  return false;
}

int kill_and_reap(const Spawned& s, int signal) {
  ::kill(s.pid, signal);
  int status = 0;
  waitpid(s.pid, &status, 0);
  return status;
}

}  // namespace lftest
