#pragma once
// Runs another process for the bench's whole-process rows (this lfview or a
// baseline binary): wall time, CPU time and peak resident memory of the
// child alone, from wait4's rusage.
#include <string>
#include <vector>

namespace lfapp::bench {

struct ProcessResult {
  int exit_code = -1;  // 128 + signal when killed
  double wall_ms = 0, cpu_ms = 0, max_rss_mb = 0;
  std::string out, err;  // what it wrote to stdout and stderr
};

// Runs argv (argv[0] a path, no shell) with stdin from /dev/null and the
// environment plus `env_extra` ("NAME=value"); stdout and stderr go through
// files named `scratch`.out and `scratch`.err. Throws std::runtime_error when
// it cannot start.
//
// The child is started by a small helper (this binary, `bench
// --measure-child`): a process started straight from the bench would report
// the bench's own peak memory, which Linux carries into the child's across
// exec, and the bench holds the thesis-size light field.
ProcessResult run_process(const std::vector<std::string>& argv, const std::string& scratch,
                          const std::vector<std::string>& env_extra = {});

// The helper: runs argv (its stdio inherited), writes "exit wall_ms cpu_ms
// max_rss_kb" into `result`, and returns the child's exit status.
int measure_child(const std::string& result, const std::vector<std::string>& argv);

// This process's own executable (/proc/self/exe).
std::string self_executable();

}  // namespace lfapp::bench
