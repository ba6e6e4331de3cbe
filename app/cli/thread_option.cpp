// `--threads N` on the root and on every command, registered in one place.
#include <memory>
#include <string>

#include "cli/commands.hpp"
#include "cli/number_options.hpp"
#include "lfview/util/thread_limit.hpp"

namespace lfapp {
namespace {

void limit_threads(int n) {
  // Lives until exit: every TBB loop of the process uses at most n threads.
  static std::unique_ptr<tbb::global_control> limit;
  limit = lf::thread_limit(n);
}

void add_to(CLI::App* app) {
  integer_in(
      app->add_option_function<int>("--threads", limit_threads,
                                    "Use at most N threads (TBB), e.g. 1 to compare with one core. "
                                    "Default: every core (or LFVIEW_THREADS)."),
      1, lf::kMaxThreads)
      ->type_name("N");
}

}  // namespace

void register_thread_option(CLI::App& app) {
  add_to(&app);
  for (CLI::App* command : app.get_subcommands([](CLI::App*) { return true; })) add_to(command);
}

}  // namespace lfapp
