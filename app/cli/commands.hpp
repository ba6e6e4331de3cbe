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

}  // namespace lfapp
