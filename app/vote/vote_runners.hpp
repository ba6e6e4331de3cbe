#pragma once
// The two ways a vote session runs: a full-screen (or windowed) kiosk on the
// real clock, or headless (EGL or OSMesa) from a script on a simulated clock.
// Both return the process exit status.
#include <memory>
#include <string>

#include "gl/headless_context.hpp"
#include "lfview/study/vote_session.hpp"
#include "vote/vote_script.hpp"

namespace lfapp::vote {

struct RunOptions {
  int interstitial_ms = 500;
  int width = 1920, height = 1080;  // headless screen, or the window when windowed
  bool windowed = false;
  std::string script;                                           // headless when set
  lfgl::HeadlessBackend backend = lfgl::HeadlessBackend::Auto;  // of a headless run
  std::vector<ScriptStep> steps;           // the script, parsed before anything else
  std::shared_ptr<ScriptedFaults> faults;  // the votes file's calls in a scripted run
};

int run_kiosk(lf::PreparedVote& prepared, const RunOptions& options);
int run_script(lf::PreparedVote& prepared, const RunOptions& options);

// The end of a run: a vote still unsaved is printed on stderr (so an operator
// can recover it by hand) and makes the status 1.
int finish(const lf::PreparedVote& prepared, int votes_saved);

}  // namespace lfapp::vote
