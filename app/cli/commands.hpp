#pragma once
// Each command of `lfview` registers itself on the root CLI11 app. A command's
// callback throws lf::InputError for bad input; main() turns it into one line
// on stderr and exit status 2.
#include <CLI/CLI.hpp>

namespace lfapp {

void register_info(CLI::App& app);
void register_render(CLI::App& app);
void register_synth(CLI::App& app);
void register_bench(CLI::App& app);
void register_vote(CLI::App& app);
void register_depth(CLI::App& app);
void register_batch(CLI::App& app);
void register_analyze(CLI::App& app);
void register_view(CLI::App& app);
void register_shot(CLI::App& app);
void register_simulate(CLI::App& app);
void register_calibrate(CLI::App& app);
// `--threads N` on the root and every command registered before it.
void register_thread_option(CLI::App& app);

// `lfview` without a command when a display exists: the viewer on the demo.
void run_default_viewer();

// lfview's exit statuses (README, "Exit status"): one table for every command.
enum ExitStatus : int {
  kExitOk = 0,
  kExitDiffers = 1,   // shot: the picture differs from its reference; bench --stress: NaN/Inf
  kExitBadInput = 2,  // lf::InputError: one line naming what is wrong and what is valid
  kExitPlatform = 3,  // lfgl::PlatformError: no display, OSMesa, EGL or OpenGL 3.3
  kExitInternal = 4,  // a bug: any other exception
};

// Thrown by a command to end lfview with this exit status (after it printed why).
struct ExitCode {
  int code;
};

}  // namespace lfapp
