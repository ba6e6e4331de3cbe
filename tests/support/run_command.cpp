#include "support/run_command.hpp"

#include <doctest/doctest.h>
#include <fcntl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "support/spawn.hpp"

namespace lftest {

CommandResult run_lfview_expecting_one_line_error(const std::vector<std::string>& args) {
  std::string cmdline;
  for (const auto& a : args) cmdline += a + " ";
  const CommandResult r = run_lfview(args);
  INFO("lfview " << cmdline);
  INFO("stderr: " << r.err);
  CHECK(r.exit_code == 2);
  CHECK(std::count(r.err.begin(), r.err.end(), '\n') == 1);
  return r;
}

std::string scratch_dir(const std::string& name) {
  std::filesystem::path dir = std::filesystem::path(LFVIEW_SCRATCH_DIR) / name;
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir.string();
}

std::string read_text(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

void write_text(const std::string& path, const std::string& text) {
  std::ofstream(path, std::ios::binary) << text;
}

std::vector<std::string> names_in(const std::string& dir) {
  std::vector<std::string> out;
  for (const auto& e : std::filesystem::directory_iterator(dir))
    out.push_back(e.path().filename().string());
  std::sort(out.begin(), out.end());
  return out;
}

std::string shared_path(const std::string& relative) {
  return std::string(LFVIEW_SHARED_DIR) + "/" + relative;
}

CommandResult run_lfview_stderr_piped(const std::vector<std::string>& args) {
  int fds[2];
  REQUIRE(pipe2(fds, O_CLOEXEC) == 0);  // the child gets fds[1] as its stderr only
  static int counter = 0;
  const std::string out_path = std::string(LFVIEW_SCRATCH_DIR) + "/piped-" +
                               std::to_string(getpid()) + "-" + std::to_string(counter++) + ".out";
  std::vector<std::string> argv = {LFVIEW_BINARY};
  argv.insert(argv.end(), args.begin(), args.end());
  const pid_t pid = spawn_process(std::move(argv), out_path, "", {}, "", fds[1]);
  close(fds[1]);
  CommandResult r;
  char buf[4096];
  for (ssize_t n; (n = read(fds[0], buf, sizeof buf)) != 0;)
    if (n > 0)
      r.err.append(buf, size_t(n));
    else if (errno != EINTR)
      break;
  close(fds[0]);
  if (pid > 0) {
    int status = 0;
    waitpid(pid, &status, 0);
    r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
  }
  r.out = read_text(out_path);
  std::filesystem::remove(out_path);
  return r;
}

CommandResult run_lfview(const std::vector<std::string>& args) {
  const Spawned s = spawn_lfview(args);  // the one place that starts processes
  CommandResult r;
  if (s.pid > 0) {
    int status = 0;
    waitpid(s.pid, &status, 0);
    r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
  }
  r.out = read_text(s.out_path);
  r.err = read_text(s.err_path);
  std::filesystem::remove(s.out_path);
  std::filesystem::remove(s.err_path);
  return r;
}

}  // namespace lftest
