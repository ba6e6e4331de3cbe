// lfview: render, inspect and test focused-plenoptic (plenoptic 2.0) light fields.
#include <CLI/CLI.hpp>
#include <cstdio>
#include <exception>
#include <memory>
#include <new>
#include <string>
#include <vector>

#include "cli/command_names.hpp"
#include "cli/commands.hpp"
#include "cli/help_formatter.hpp"
#include "gl/glfw_window.hpp"
#include "gl/platform_error.hpp"
#include "lfview/util/atomic_file.hpp"
#include "lfview/util/error.hpp"
#include "lfview/util/thread_limit.hpp"

int main(int argc, char** argv) {
  lf::remove_temporaries_on_interrupt();  // an interrupted write leaves no temporary
  CLI::App app{
      "lfview: render, inspect, benchmark and subjectively test focused-plenoptic light fields.\n"
      "Give FILE as 'demo' to use the embedded demo light field."};
  app.formatter(std::make_shared<lfapp::HelpFormatter>());  // before the commands: they inherit it
  app.set_help_all_flag("--help-all", "Print the help of every command.");
  app.set_version_flag("--version", "lfview " LFVIEW_VERSION, "Print the version and exit.");
  app.require_subcommand(0, 1);
  lfapp::register_info(app);
  lfapp::register_render(app);
  lfapp::register_synth(app);
  lfapp::register_bench(app);
  lfapp::register_vote(app);
  lfapp::register_depth(app);
  lfapp::register_batch(app);
  lfapp::register_analyze(app);
  lfapp::register_view(app);
  lfapp::register_shot(app);
  lfapp::register_simulate(app);
  lfapp::register_calibrate(app);
  lfapp::register_thread_option(app);  // after every command
  std::vector<std::string> commands;
  for (const CLI::App* c : app.get_subcommands([](const CLI::App*) { return true; }))
    commands.push_back(c->get_name());
  // Every message has one prefix: "lfview render: ...", or "lfview: ..." outside a command.
  const std::string command = lfapp::command_in(argc, argv, commands);
  const std::string prefix = command.empty() ? "lfview" : "lfview " + command;
  auto say = [&](std::string message, const char* tail = "") {
    message = lfapp::without_prefix(lfapp::without_library_tag(message));
    std::fprintf(stderr, "%s: %s%s\n", prefix.c_str(), message.c_str(), tail);
  };
  if (const std::string unknown = lfapp::unknown_command_message(argc, argv, commands);
      !unknown.empty()) {
    say(unknown);
    return 2;
  }
  try {
    const auto thread_limit = lf::thread_limit_from_environment();
    app.parse(argc, argv);
    // No command: the viewer when there is a display, else the help.
    if (app.get_subcommands().empty()) {
      if (!lfgl::GlfwWindow::display_available()) {
        std::printf("%s", app.help().c_str());
        return 0;
      }
      lfapp::run_default_viewer();
    }
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    say(e.what(), " (see --help)");
    return 2;
  } catch (const lfapp::ExitCode& e) {
    return e.code;
  } catch (const lf::InputError& e) {
    say(e.what());
    return 2;
  } catch (const lfgl::PlatformError& e) {
    say(std::string("platform unavailable: ") + e.what());
    return lfapp::kExitPlatform;
  } catch (const std::bad_alloc&) {
    say("out of memory (lower the image size or --max-pixels)");
    return 2;
  } catch (const std::exception& e) {
    say(std::string("internal error: ") + e.what());
    return lfapp::kExitInternal;
  }
  return 0;
}
