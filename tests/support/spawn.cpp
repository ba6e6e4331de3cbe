#include "support/spawn.hpp"

#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <thread>

extern char** environ;

namespace lftest {

Spawned spawn_lfview(const std::vector<std::string>& args) {
  return spawn_lfview_env(args, {});
}

pid_t spawn_process(std::vector<std::string> argv_s, const std::string& out_path,
                    const std::string& err_path, const std::vector<std::string>& env_extra,
                    const std::string& fd3_path, int err_fd) {
  std::vector<char*> argv;
  for (auto& a : argv_s) argv.push_back(a.data());
  argv.push_back(nullptr);
  const auto or_null = [](const std::string& path) {
    return path.empty() ? "/dev/null" : path.c_str();
  };
  posix_spawn_file_actions_t fa;
  posix_spawn_file_actions_init(&fa);
  posix_spawn_file_actions_addopen(&fa, 0, "/dev/null", O_RDONLY, 0);
  posix_spawn_file_actions_addopen(&fa, 1, or_null(out_path), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  if (err_fd >= 0)
    posix_spawn_file_actions_adddup2(&fa, err_fd, 2);
  else
    posix_spawn_file_actions_addopen(&fa, 2, or_null(err_path), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  if (!fd3_path.empty())
    posix_spawn_file_actions_addopen(&fa, 3, fd3_path.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  std::vector<std::string> env_s;
  for (char** e = environ; *e; ++e) env_s.push_back(*e);
  env_s.insert(env_s.end(), env_extra.begin(), env_extra.end());
  std::vector<char*> envp;
  for (auto& e : env_s) envp.push_back(e.data());
  envp.push_back(nullptr);
  pid_t pid = -1;
  if (posix_spawn(&pid, argv[0], &fa, nullptr, argv.data(), envp.data()) != 0) pid = -1;
  posix_spawn_file_actions_destroy(&fa);
  return pid;
}

Spawned spawn_lfview_env(const std::vector<std::string>& args,
                         const std::vector<std::string>& env_extra) {
  static int counter = 0;
  std::filesystem::create_directories(LFVIEW_SCRATCH_DIR);
  Spawned s;
  const std::string base = std::string(LFVIEW_SCRATCH_DIR) + "/spawn-" + std::to_string(getpid()) +
                           "-" + std::to_string(counter++);
  s.out_path = base + ".out";
  s.err_path = base + ".err";
  std::vector<std::string> argv = {LFVIEW_BINARY};
  argv.insert(argv.end(), args.begin(), args.end());
  s.pid = spawn_process(std::move(argv), s.out_path, s.err_path, env_extra);
  return s;
}

bool wait_for_output(const Spawned& s, const std::string& text, double limit_s) {
  return wait_until(
      s, [&] { return read_text(s.out_path).find(text) != std::string::npos; }, limit_s);
}

bool wait_until(const Spawned& s, const std::function<bool()>& happened, double limit_s) {
  const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(limit_s);
  while (std::chrono::steady_clock::now() < end) {
    if (happened()) return true;
    // Exited (not reaped here, so that kill_and_reap still reaps this pid).
    siginfo_t info{};
    if (waitid(P_PID, id_t(s.pid), &info, WEXITED | WNOHANG | WNOWAIT) == 0 && info.si_pid == s.pid)
      return happened();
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

namespace lftest {

VirtualDisplay::VirtualDisplay() {
  const char* xvfb = "/usr/bin/Xvfb";
  if (access(xvfb, X_OK) != 0) return;
  std::filesystem::create_directories(LFVIEW_SCRATCH_DIR);
  const std::string fd_file =
      std::string(LFVIEW_SCRATCH_DIR) + "/xvfb-" + std::to_string(getpid()) + ".display";
  pid_ = spawn_process({xvfb, "-displayfd", "3", "-screen", "0", "1280x800x24", "-nolisten", "tcp"},
                       "", "", {}, fd_file);
  // Xvfb writes the display number once it accepts connections: the event
  // waited for (the limit only guards against a hang, as in wait_until).
  const Spawned xvfb_process{pid_, "", ""};
  const bool ready = pid_ > 0 && wait_until(xvfb_process, [&] {
                       const std::string n = read_text(fd_file);
                       return !n.empty() && n.back() == '\n';
                     });
  if (ready) {
    const std::string n = read_text(fd_file);
    display_ = ":" + n.substr(0, n.size() - 1);
  }
  std::filesystem::remove(fd_file);
}

VirtualDisplay::~VirtualDisplay() {
  if (pid_ <= 0) return;
  ::kill(pid_, SIGTERM);
  int status = 0;
  waitpid(pid_, &status, 0);
}

}  // namespace lftest
