// `--threads N` on the root and on every command, registered in one place.
#include <tbb/global_control.h>

#include <memory>
#include <string>

#include "cli/commands.hpp"

namespace lfapp {
namespace {

void limit_threads(int n) {
  // Lives until exit: every TBB loop of the process uses at most n threads.
  static std::unique_ptr<tbb::global_control> limit;
  limit = std::make_unique<tbb::global_control>(tbb::global_control::max_allowed_parallelism,
                                                size_t(n));
}

void add_to(CLI::App* app) {
  app->add_option_function<int>("--threads", limit_threads,
                                "Use at most N threads (TBB), e.g. 1 to compare with one core. "
                                "Default: every core.")
      ->type_name("N")
      ->check(CLI::Range(1, 4096));
}

}  // namespace

void register_thread_option(CLI::App& app) {
  add_to(&app);
  for (CLI::App* command : app.get_subcommands([](CLI::App*) { return true; })) add_to(command);
}

}  // namespace lfapp
