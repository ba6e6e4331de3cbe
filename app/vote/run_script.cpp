// Scripted headless sessions: headless frames (EGL or OSMesa), a simulated clock, input from a
// script (vote_script.hpp), a trace of every state change on stdout.
#include <sys/resource.h>
#include <unistd.h>

#include <cstdio>

#include "gl/headless_session.hpp"
#include "lfview/image/image_io.hpp"
#include "lfview/util/error.hpp"
#include "vote/vote_app.hpp"
#include "vote/vote_runners.hpp"
#include "vote/vote_script.hpp"

namespace lfapp::vote {
namespace {

class ScriptRunner {
 public:
  ScriptRunner(lf::PreparedVote& p, const RunOptions& o)
      : faults_(o.faults),
        session_(o.backend, o.width, o.height),
        screen_{o.width, o.height, p.session->presentation.image_height},
        app_(p, clock_, screen_, o.interstitial_ms, stdout) {
    frame({});
  }

  // Runs the steps; false when the script asked to quit.
  void run(const std::vector<ScriptStep>& steps, const std::string& source) {
    for (const ScriptStep& s : steps) {
      step(s, source);
      if (app_.quit_requested()) break;
    }
  }
  VoteApp& app() { return app_; }

 private:
  void frame(lfgl::HeadlessInput in) {
    in.mouse_x = mouse_x_;
    in.mouse_y = mouse_y_;
    app_.wait_for_decode();
    session_.frame([this] { app_.frame(); }, in);
    for (const auto& [name, rect] : app_.widgets()) seen_[name] = rect;
  }

  void press(const KeyPress& k) {
    lfgl::HeadlessInput down;
    down.keys_down = {k.key};
    down.ctrl = k.ctrl, down.shift = k.shift, down.alt = k.alt;
    frame(down);
    frame({});
  }

  void click(const std::string& widget, const ScriptStep& s, const std::string& source) {
    auto it = seen_.find(widget);
    if (it == seen_.end())
      throw lf::InputError(source + ":" + std::to_string(s.line) + ": no '" + widget +
                           "' has been on the screen yet");
    // Where it is (or was: a click on the gray interstitial must do nothing).
    mouse_x_ = float(it->second.x + it->second.width / 2);
    mouse_y_ = float(it->second.y + it->second.height / 2);
    frame({});
    lfgl::HeadlessInput down;
    down.mouse_down[0] = true;
    frame(down);
    frame({});  // the click lands on release
    frame({});  // and the screen shows what it did
  }

  void wait(int64_t ms) {
    frame({});  // the screen as it is now, before time passes
    const int64_t end = clock_.now_ms() + ms;
    while (auto d = app_.next_deadline()) {
      if (*d > end) break;
      clock_.set(std::max(*d, clock_.now_ms()));
      frame({});  // the frame acts on the deadline, as the window's timed wake-up does
    }
    clock_.set(end);
    frame({});
  }

  void step(const ScriptStep& s, const std::string& source) {
    using K = ScriptStep::Kind;
    switch (s.kind) {
      case K::Key:
        for (const KeyPress& k : s.keys) press(k);
        break;
      case K::Click:
        click(s.text, s, source);
        break;
      case K::Vote: {
        press(*lfgl::parse_key_chord(std::to_string(s.number - lf::kMinScore + 1)));
        press(*lfgl::parse_key_chord("Enter"));
        break;
      }
      case K::Wait:
        wait(s.number);
        break;
      case K::Shot: {
        const lf::Image shot = session_.settle([this] { app_.frame(); });
        // A screenshot is the test's, not the session's: an fsize-limit must not stop it.
        rlimit saved{}, open{};
        getrlimit(RLIMIT_FSIZE, &saved);
        open = saved;
        open.rlim_cur = open.rlim_max;
        setrlimit(RLIMIT_FSIZE, &open);
        lf::save_png(s.text, shot);
        setrlimit(RLIMIT_FSIZE, &saved);
        std::printf("t=%lld shot=%s\n", (long long)clock_.now_ms(), s.text.c_str());
        break;
      }
      case K::Pause:
        std::printf("t=%lld paused line=%d\n", (long long)clock_.now_ms(), s.line);
        std::fflush(stdout);
        for (;;) pause();  // until killed
      case K::FailWrites:
        if (faults_) faults_->failures_left = s.number;
        break;
      case K::FsizeLimit: {
        rlimit r{};
        getrlimit(RLIMIT_FSIZE, &r);
        r.rlim_cur = s.number < 0 ? r.rlim_max : rlim_t(s.number);
        if (setrlimit(RLIMIT_FSIZE, &r) != 0)
          throw lf::InputError(source + ":" + std::to_string(s.line) +
                               ": cannot set the file size limit");
        break;
      }
    }
    std::fflush(stdout);
  }

  lf::SimulatedClock clock_;
  std::shared_ptr<ScriptedFaults> faults_;
  lfgl::HeadlessSession session_;
  lf::ScreenGeometry screen_;
  VoteApp app_;
  float mouse_x_ = -1e6f, mouse_y_ = -1e6f;
  std::map<std::string, lf::PixelRect> seen_;
};

}  // namespace

int run_script(lf::PreparedVote& prepared, const RunOptions& options) {
  ScriptRunner runner(prepared, options);
  runner.run(options.steps, options.script);
  return finish(prepared, runner.app().votes_saved());
}

int finish(const lf::PreparedVote& p, int votes_saved) {
  std::printf("%d votes saved in this run to %s\n", votes_saved, p.votes_path.c_str());
  if (p.votes && p.votes->pending()) {
    // The file ends at its last saved vote when the failed write was cut back.
    std::fprintf(
        stderr,
        "lfview vote: a vote could not be saved (%s); %s ends %s; here is the unsaved row, to "
        "add at its end by hand once the disk has room (or start the session again: it "
        "resumes at this vote):\n%s",
        p.votes->error().c_str(), p.votes_path.c_str(),
        p.votes->ends_clean() ? "with the last saved vote"
                              : "in part of this row (cut it off first)",
        p.votes->pending_text().c_str());
    return 1;
  }
  return 0;
}

}  // namespace lfapp::vote
