// The real kiosk: a full-screen GLFW window (or a window with --windowed),
// the system clock, and a loop that sleeps until input or the next deadline.
#include <cstdio>

#include "gl/gl_api.hpp"
#include "gl/glfw_window.hpp"
#include "gl/imgui_driver.hpp"
#include "gl/window_loop.hpp"
#include "lfview/util/error.hpp"
#include "vote/vote_app.hpp"
#include "vote/vote_input.hpp"
#include "vote/vote_runners.hpp"
#include "vote/vote_style.hpp"

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>

namespace lfapp::vote {

int run_kiosk(lf::PreparedVote& prepared, const RunOptions& o) {
  lfgl::GlfwWindow window({o.width, o.height, "lfview vote", !o.windowed});
  lfgl::load_gl(lfgl::GlfwWindow::get_proc());
  lfgl::ImGuiDriver driver(window);
  int fw = 0, fh = 0;
  window.framebuffer_size(fw, fh);
  lf::SystemClock clock;
  VoteApp app(prepared, clock, {fw, fh, prepared.session->presentation.image_height},
              o.interstitial_ms, nullptr);
  std::printf(
      "lfview vote: participant %s, version %d, starts at pair %s; votes go to %s; %s quits\n",
      prepared.participant.c_str(), prepared.version,
      lf::trial_progress(prepared.schedule, prepared.first).c_str(), prepared.votes_path.c_str(),
      kQuitChord);
  std::fflush(stdout);

  bool first_frame = true;
  lfgl::WindowLoopOptions loop;
  for (float& c : loop.clear_rgb) c = kMidGray / 255.f;
  lfgl::run_window_loop(
      window, driver,
      [&] {
        app.frame();
        // A kiosk closes only on the chord; a window may also be closed.
        if (!o.windowed) glfwSetWindowShouldClose(window.handle(), GLFW_FALSE);
        const bool gray = app.kiosk().state() == lf::KioskState::Interstitial;
        glfwSetInputMode(window.handle(), GLFW_CURSOR,
                         gray ? GLFW_CURSOR_HIDDEN : GLFW_CURSOR_NORMAL);
        lfgl::FrameRequest r;
        r.close = app.quit_requested();
        if (auto d = app.next_deadline())
          r.wake_after_s = std::max<double>(0, double(*d - clock.now_ms()) / 1000.0);
        if (app.waiting_for_decode()) r.wake_after_s = 0.005;
        if (first_frame) {
          std::printf("lfview vote: window ready, %dx%d\n", fw, fh);
          std::fflush(stdout);
          first_frame = false;
        }
        return r;
      },
      loop);
  return finish(prepared, app.votes_saved());
}

}  // namespace lfapp::vote
