// `lfview vote`: the paired-comparison kiosk (spec voting.md, docs/session-format.md).
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <memory>
#include <string>

#include "cli/backend_option.hpp"
#include "cli/commands.hpp"
#include "cli/number_options.hpp"
#include "cli/size_option.hpp"
#include "gl/glfw_window.hpp"
#include "gl/platform_error.hpp"
#include "lfview/study/vote_session.hpp"
#include "lfview/util/error.hpp"
#include "lfview/util/paths.hpp"
#include "vote/vote_input.hpp"
#include "vote/vote_runners.hpp"

namespace lfapp {
namespace {

struct VoteOptions {
  std::string session, participant, votes, script, size;
  int version = kNoVersion;
  static constexpr int kNoVersion = std::numeric_limits<int>::min();
  int interstitial_ms = -1;
  bool windowed = false, print_schedule = false;
  lfgl::HeadlessBackend backend = lfgl::HeadlessBackend::Auto;
  CLI::Option* backend_option = nullptr;  // to tell whether --backend was given
};

void print_schedule(const lf::PreparedVote& p) {
  const std::string progress =
      p.first == p.schedule.size()
          ? "finished (all " + std::to_string(p.schedule.size()) + " voted)"
          : "resumes at " + std::to_string(p.first + 1) + " of " +
                std::to_string(p.schedule.size());
  std::printf("# session %s, participant %s, version %d, shuffle seed 0x%016llx, %s\n",
              p.session->name.c_str(), p.participant.c_str(), p.version, (unsigned long long)p.seed,
              progress.c_str());
  std::printf("trial,test,pair_id,order,left,right\n");
  for (const auto& t : p.schedule)
    if (t.pending)
      std::printf("%s,adaptive,,,,\n", t.label.c_str());  // chosen when it is due
    else
      std::printf("%s,%s,%s,%s,%s,%s\n", t.label.c_str(),
                  t.training ? "training" : t.test_id.c_str(), t.pair_id.c_str(),
                  lf::order_name(t.order).c_str(), t.left->path.c_str(), t.right->path.c_str());
}

}  // namespace

void register_vote(CLI::App& app) {
  auto o = std::make_shared<VoteOptions>();
  CLI::App* cmd =
      app.add_subcommand("vote",
                         "Run a paired-comparison test session full screen: pairs side by side, "
                         "the seven-level scale, a gray "
                         "pause after each vote, every vote saved to disk at once. Leave with " +
                             std::string(vote::kQuitChord) + ".");
  cmd->add_option("SESSION", o->session, "Session file (JSON, see docs/session-format.md).")
      ->required();
  cmd->add_option("--participant", o->participant,
                  "Participant ID (letters, digits, _ - .). Default: the first of P001, P002, ... "
                  "not yet in the "
                  "votes file. The same ID resumes after its last recorded vote.");
  integer_in(cmd->add_option("--version", o->version,
                             "Test version (thesis table 8). Default: the participant's recorded "
                             "one, or the versions in turn "
                             "for new participants."),
             1, 1000000);
  cmd->add_option("--votes", o->votes,
                  "Votes file (CSV) to append to; created with its header if missing. Default "
                  "SESSION-votes.csv "
                  "beside the session file.");
  cmd->add_flag("--windowed", o->windowed,
                "Run in a window instead of full screen (for trying a session out).");
  integer_in(
      cmd->add_option(
          "--interstitial-ms", o->interstitial_ms,
          "Length of the mid-gray screen after each vote, 0..10000 ms. Default: the session's "
          "presentation.interstitial_ms, or 500."),
      0, 10000);
  cmd->add_option(
      "--script", o->script,
      "Run headless (--backend) with input from this script file and a simulated clock, "
      "printing every "
      "state change; for tests and dry runs (commands in app/vote/vote_script.hpp).");
  o->backend_option = add_backend_option(cmd, o->backend);
  cmd->add_option("--size", o->size,
                  "Screen size WxH of a --script run (default 1920x1080), or the window's with "
                  "--windowed (default "
                  "1280x800).");
  cmd->add_flag("--print-schedule", o->print_schedule,
                "Check everything, print the participant's presentation order as CSV and exit "
                "(creates no file).");
  cmd->callback([o] {
    lf::require_input_file("SESSION", o->session);
    if (!o->script.empty()) lf::require_input_file("--script", o->script);
    if (o->script.empty() && o->backend_option->count() > 0)
      throw lf::InputError("--backend applies to --script runs only (the kiosk draws in a window)");
    lf::VoteRequest req;
    req.session_path = o->session;
    req.participant = o->participant;
    if (o->version != VoteOptions::kNoVersion) req.version = o->version;
    req.votes_path = o->votes;
    req.dry_run = o->print_schedule;
    vote::RunOptions run;
    if (!o->size.empty())
      parse_size(o->size, {320, 240}, run.width, run.height, "1920x1080");
    else if (o->windowed)
      run.width = 1280, run.height = 800;
    if (o->interstitial_ms != -1 && (o->interstitial_ms < 0 || o->interstitial_ms > 10000))
      throw lf::InputError("--interstitial-ms " + std::to_string(o->interstitial_ms) +
                           ": expected 0..10000");
    run.windowed = o->windowed;
    run.script = o->script;
    run.backend = o->backend;
    if (!run.script.empty()) {
      run.steps = vote::load_script(run.script);
      run.faults = std::make_shared<vote::ScriptedFaults>();
      req.file_calls = run.faults;
    }
    if (run.script.empty() && !o->print_schedule && !lfgl::GlfwWindow::display_available()) {
      lf::VoteRequest check = req;  // a bad session is reported before the missing display
      check.dry_run = true;
      lf::prepare_vote(check);
      throw lfgl::PlatformError(
          "no display (DISPLAY or WAYLAND_DISPLAY is not set); use --script for a "
          "headless run");
    }
    // A file-size limit must make write() fail (EFBIG), not kill the process.
    std::signal(SIGXFSZ, SIG_IGN);
    lf::PreparedVote prepared =
        lf::prepare_vote(req);  // every check happens here, before any screen
    if (prepared.votes && !prepared.votes->repair_note().empty())
      std::fprintf(stderr, "lfview vote: %s\n", prepared.votes->repair_note().c_str());
    run.interstitial_ms = o->interstitial_ms >= 0 ? o->interstitial_ms
                                                  : prepared.session->presentation.interstitial_ms;
    if (o->print_schedule) {
      print_schedule(prepared);
      return;
    }
    const int status =
        run.script.empty() ? vote::run_kiosk(prepared, run) : vote::run_script(prepared, run);
    if (status != 0) {  // an unsaved vote: already reported on stderr
      std::fflush(nullptr);
      std::exit(status);
    }
  });
}

}  // namespace lfapp
