#include "support/run_command.hpp"

#include <sys/wait.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "support/spawn.hpp"

namespace lftest {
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

std::string shared_path(const std::string& relative) {
  return std::string(LFVIEW_SHARED_DIR) + "/" + relative;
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
