#include "bench/process.hpp"

#include <fcntl.h>
#include <spawn.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "bench/probe.hpp"

extern char** environ;

namespace lfapp::bench {
namespace {

std::string read_all(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

}  // namespace

namespace {

// posix_spawn of argv with these file actions and environment; waits and
// returns the wait status, the rusage and the wall time.
struct Waited {
  int status = 0;
  rusage usage{};
  double wall_ms = 0;
};

Waited spawn_and_wait(const std::vector<std::string>& argv, const posix_spawn_file_actions_t* fa,
                      char* const* env) {
  std::vector<char*> args;
  for (const std::string& a : argv) args.push_back(const_cast<char*>(a.c_str()));
  args.push_back(nullptr);
  Waited w;
  const auto t0 = Clock::now();
  pid_t pid = -1;
  const int err = posix_spawn(&pid, args[0], fa, nullptr, args.data(), env);
  if (err != 0) throw std::runtime_error("cannot start " + argv[0] + ": " + std::strerror(err));
  while (wait4(pid, &w.status, 0, &w.usage) < 0 && errno == EINTR) {
  }
  w.wall_ms = elapsed_ms(t0);
  return w;
}

int exit_code(int status) {
  return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
}

}  // namespace

int measure_child(const std::string& result, const std::vector<std::string>& argv) {
  if (argv.empty()) throw std::runtime_error("--measure-child: no command");
  const Waited w = spawn_and_wait(argv, nullptr, environ);
  const double cpu_ms = (w.usage.ru_utime.tv_sec + w.usage.ru_stime.tv_sec) * 1e3 +
                        (w.usage.ru_utime.tv_usec + w.usage.ru_stime.tv_usec) / 1e3;
  std::ofstream(result) << exit_code(w.status) << " " << w.wall_ms << " " << cpu_ms << " "
                        << w.usage.ru_maxrss << "\n";
  return exit_code(w.status);
}

ProcessResult run_process(const std::vector<std::string>& argv, const std::string& scratch,
                          const std::vector<std::string>& env_extra) {
  const std::string out_path = scratch + ".out", err_path = scratch + ".err",
                    result_path = scratch + ".result";
  posix_spawn_file_actions_t fa;
  posix_spawn_file_actions_init(&fa);
  posix_spawn_file_actions_addopen(&fa, 0, "/dev/null", O_RDONLY, 0);
  posix_spawn_file_actions_addopen(&fa, 1, out_path.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_addopen(&fa, 2, err_path.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  std::vector<std::string> env_text;
  for (char** e = environ; *e; ++e) env_text.push_back(*e);
  for (const std::string& e : env_extra) env_text.push_back(e);
  std::vector<char*> env;
  for (std::string& e : env_text) env.push_back(e.data());
  env.push_back(nullptr);
  std::vector<std::string> helper = {self_executable(), "bench", "--measure-child", result_path,
                                     "--"};
  helper.insert(helper.end(), argv.begin(), argv.end());
  std::error_code ec;
  std::filesystem::remove(result_path, ec);
  const Waited w = spawn_and_wait(helper, &fa, env.data());
  posix_spawn_file_actions_destroy(&fa);
  ProcessResult r;
  std::istringstream result(read_all(result_path));
  long max_rss_kb = 0;
  if (!(result >> r.exit_code >> r.wall_ms >> r.cpu_ms >> max_rss_kb))
    r.exit_code = exit_code(w.status) ? exit_code(w.status) : 127;  // the helper failed
  r.max_rss_mb = max_rss_kb / 1024.0;
  r.out = read_all(out_path);
  r.err = read_all(err_path);
  for (const std::string& p : {out_path, err_path, result_path}) std::filesystem::remove(p, ec);
  return r;
}

std::string self_executable() {
  std::error_code ec;
  const std::filesystem::path p = std::filesystem::read_symlink("/proc/self/exe", ec);
  if (ec) throw std::runtime_error("cannot find this lfview binary (/proc/self/exe)");
  return p.string();
}

}  // namespace lfapp::bench
