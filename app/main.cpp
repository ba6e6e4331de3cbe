// lfview: render, inspect and test focused-plenoptic (plenoptic 2.0) light fields.
#include <CLI/CLI.hpp>

#include <cstdio>
#include <exception>
#include <new>

#include "cli/commands.hpp"
#include "gl/glfw_window.hpp"
#include "lfview/util/error.hpp"

int main(int argc, char** argv) {
  CLI::App app{"lfview: render, inspect, benchmark and subjectively test focused-plenoptic light fields.\n"
               "Give FILE as 'demo' to use the embedded demo light field."};
  app.set_help_all_flag("--help-all", "Print the help of every command.");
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
  lfapp::register_thread_option(app);  // after every command
  try {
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
  } catch (const CLI::ParseError& e) {
    std::fprintf(stderr, "lfview: %s (see --help)\n", e.what());
    return 2;
  } catch (const lfapp::ExitCode& e) {
    return e.code;
  } catch (const lf::InputError& e) {
    std::fprintf(stderr, "lfview: %s\n", e.what());
    return 2;
  } catch (const std::bad_alloc&) {
    std::fprintf(stderr, "lfview: out of memory (lower the image size or --max-pixels)\n");
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "lfview: internal error: %s\n", e.what());
    return 1;
  }
  return 0;
}
