// The real kiosk window (GLFW on Xvfb): it opens full screen, draws, and
// waits for input without a busy loop.
#include <doctest/doctest.h>
#include <signal.h>
#include <sys/wait.h>

#include <filesystem>

#include "support/skip.hpp"
#include "support/spawn.hpp"
#include "support/vote_fixture.hpp"

TEST_CASE("vote window: the full-screen kiosk opens on a display and draws its start screen") {
  lftest::VirtualDisplay x;
  if (x.display().empty()) {
    LFTEST_SKIP("Xvfb is not available");
  }
  const auto f = lftest::make_vote_fixture("window-smoke");
  const lftest::Spawned s =
      lftest::spawn_lfview_env({"vote", f.session_path}, {"DISPLAY=" + x.display()});
  const bool ready = lftest::wait_for_output(s, "window ready, 1280x800");
  INFO(lftest::read_text(s.out_path) << lftest::read_text(s.err_path));
  CHECK(ready);
  // Still running (waiting for the participant), so the signal is what ends it.
  const int status = lftest::kill_and_reap(s, SIGTERM);
  CHECK((WIFSIGNALED(status) && WTERMSIG(status) == SIGTERM));
  CHECK(lftest::read_text(s.out_path)
            .find("participant P001, version 1, starts at pair practice 1 / 1") !=
        std::string::npos);
}

TEST_CASE(
    "vote window: without a display the kiosk says so (platform unavailable, exit 3) and creates "
    "nothing") {
  const auto f = lftest::make_vote_fixture("window-none");
  const lftest::Spawned s =
      lftest::spawn_lfview_env({"vote", f.session_path}, {"DISPLAY=", "WAYLAND_DISPLAY="});
  int status = 0;
  waitpid(s.pid, &status, 0);
  CHECK((WIFEXITED(status) && WEXITSTATUS(status) == 3));
  CHECK(lftest::read_text(s.err_path)
            .find("lfview vote: platform unavailable: no display (DISPLAY or WAYLAND_DISPLAY is "
                  "not set); use --script") != std::string::npos);
  CHECK_FALSE(std::filesystem::exists(f.votes_path));
}
