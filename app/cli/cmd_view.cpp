// `lfview view`: the interactive viewer in a GLFW window. Also what `lfview`
// runs without a command when a display exists.
#include <cstdio>
#include <limits>
#include <memory>

#include "cli/commands.hpp"
#include "cli/number_options.hpp"
#include "cli/size_option.hpp"
#include "cli/viewer_options.hpp"
#include "gl/gl_api.hpp"
#include "gl/glfw_window.hpp"
#include "gl/imgui_driver.hpp"
#include "gl/platform_error.hpp"
#include "gl/window_loop.hpp"
#include "lfview/util/error.hpp"

namespace lfapp {
namespace {

struct ViewOptions {
  ViewerCliOptions viewer;
  std::string size = "1280x800";
  long frames = 0;
};

void run_view(const ViewOptions& o) {
  int w = 0, h = 0;
  parse_size(o.size, {320, 240}, w, h, "1280x800");
  std::vector<ScriptCommand> script = viewer_script(o.viewer);
  const auto sources = viewer_sources(o.viewer);
  if (!lfgl::GlfwWindow::display_available())
    throw lfgl::PlatformError(
        "no display (DISPLAY and WAYLAND_DISPLAY are unset); use lfview shot headless");
  auto window =
      std::make_unique<lfgl::GlfwWindow>(lfgl::GlfwWindow::Options{w, h, "lfview", false});
  lfgl::load_gl(lfgl::GlfwWindow::get_proc());
  lfgl::ImGuiDriver driver(*window);
  Viewer viewer(ViewerOptions{}, [] { lfgl::GlfwWindow::wake(); });
  for (size_t i = 0; i < sources.size(); ++i) viewer.add_source(sources[i], i == 0);
  window->on_drop = [&](const std::vector<std::string>& paths) { viewer.drop_files(paths); };
  ScriptRunner runner(std::move(script), false);
  runner.print = [](const std::string& line) { std::printf("%s\n", line.c_str()); };
  long frames = 0;
  lfgl::WindowLoopOptions loop;
  loop.after_present = [&] { viewer.after_frame(); };
  lfgl::run_window_loop(
      *window, driver,
      [&] {
        const bool scripted = !runner.done();
        if (scripted) runner.before_frame(viewer);
        viewer.draw();
        if (viewer.fullscreen() != window->fullscreen())
          window->set_fullscreen(viewer.fullscreen());
        lfgl::FrameRequest r;
        ++frames;
        r.close = runner.quit() || (o.frames > 0 && frames >= o.frames);
        // A running script or a progress bar needs frames without input.
        r.wake_after_s = scripted || (o.frames > 0) ? 0.0 : viewer.wake_after();
        return r;
      },
      loop);
  std::printf("lfview view: %ld frames\n", frames);
}

}  // namespace

void register_view(CLI::App& app) {
  auto o = std::make_shared<ViewOptions>();
  CLI::App* cmd = app.add_subcommand(
      "view", "Open the interactive viewer (GLFW + Dear ImGui) on light fields.");
  add_viewer_options(cmd, o->viewer, false);
  cmd->add_option("--size", o->size, "Window size WxH in pixels. Default 1280x800.");
  integer_in(cmd->add_option("--frames", o->frames,
                             "Quit after this many frames (for tests). Default: run until closed."),
             1, std::numeric_limits<long>::max());
  cmd->callback([o] { run_view(*o); });
}

void run_default_viewer() {
  ViewOptions o;
  run_view(o);
}

}  // namespace lfapp
