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
// `--threads N` on the root and every command registered before it.
void register_thread_option(CLI::App& app);

// `lfview` without a command when a display exists: the viewer on the demo.
void run_default_viewer();

// Thrown by a command to end lfview with this exit status (after it printed why).
struct ExitCode {
  int code;
};

}  // namespace lfapp
