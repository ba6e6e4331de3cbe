// The kiosk state machine on a simulated clock: the flow of screens, the
// scale, the interstitial's length and deaf input, and saving before going on.
#include <doctest/doctest.h>

#include "lfview/study/adaptive_chooser.hpp"
#include "lfview/study/kiosk.hpp"
#include "support/vote_fixture.hpp"

namespace {

// Remembers rows; fails while `failing` is set.
class MemorySink : public lf::VoteSink {
 public:
  std::vector<lf::VoteRow> rows;
  bool failing = false;
  bool save(const lf::VoteRow& r) override {
    pending_ = r;
    has_pending_ = true;
    return retry();
  }
  bool retry() override {
    if (!has_pending_) return true;
    if (failing) {
      error_ = "No space left on device";
      return false;
    }
    rows.push_back(pending_);
    has_pending_ = false;
    return true;
  }
  bool pending() const override { return has_pending_; }
  const std::string& error() const override { return error_; }

 private:
  lf::VoteRow pending_;
  bool has_pending_ = false;
  std::string error_;
};

struct Rig {
  lf::Session session = lf::parse_session(lftest::vote_fixture_json(), "s.json", "");
  MemorySink sink;
  lf::SimulatedClock clock;
  std::vector<lf::Trial> schedule = lf::build_schedule(session, 1, "P007");
  lf::Kiosk kiosk;

  explicit Rig(size_t first = 0, int interstitial_ms = 500, std::optional<int> default_score = {},
               int min_view_ms = 0)
      : kiosk(schedule, first, sink, clock,
              {"P007", "fixture", 1, interstitial_ms, 1000, default_score, min_view_ms}) {}

  // Advances to the deadline, as the app's loop does.
  void wait(int64_t ms) {
    const int64_t end = clock.now_ms() + ms;
    while (auto d = kiosk.next_deadline()) {
      if (*d > end) break;
      clock.set(std::max(*d, clock.now_ms()));
      kiosk.tick();
    }
    clock.set(end);
  }
};

}  // namespace

TEST_CASE("kiosk: start, training, training done, test trials, end") {
  Rig r;
  auto& k = r.kiosk;
  CHECK(k.state() == lf::KioskState::Start);
  CHECK_FALSE(k.vote());
  CHECK(k.start());
  CHECK(k.state() == lf::KioskState::Trial);
  CHECK(k.current()->training);
  r.wait(800);
  CHECK(k.select(2));
  CHECK(k.vote());
  CHECK(k.state() == lf::KioskState::Interstitial);
  r.wait(500);
  CHECK(k.state() == lf::KioskState::TrainingDone);
  CHECK(k.start());
  for (int i = 1; i <= 4; ++i) {
    REQUIRE(k.state() == lf::KioskState::Trial);
    CHECK(k.current()->label == std::to_string(i));
    r.wait(1000 + i);
    k.nudge(-1);
    k.vote();
    r.wait(500);
  }
  CHECK(k.state() == lf::KioskState::End);
  REQUIRE(r.sink.rows.size() == 5);
  CHECK(r.sink.rows[0].trial == "T1");
  CHECK(r.sink.rows[0].score == 2);
  CHECK(r.sink.rows[0].rt_ms == 800);
  CHECK(r.sink.rows[0].time_utc == "2000-01-01T00:00:00.800Z");
  CHECK(r.sink.rows[1].trial == "1");
  CHECK(r.sink.rows[1].score == -1);
  CHECK(r.sink.rows[4].rt_ms == 1004);
  CHECK(r.sink.rows[1].participant == "P007");
  CHECK(r.sink.rows[1].session == "fixture");
  CHECK(r.sink.rows[1].left == r.schedule[1].left->path);
}

TEST_CASE("kiosk: nothing is selected when a pair appears, Vote records nothing before a choice") {
  Rig r;
  auto& k = r.kiosk;
  k.start();
  CHECK_FALSE(k.has_choice());
  CHECK_FALSE(k.can_vote());
  r.wait(1300);
  CHECK_FALSE(k.vote());  // as Enter 1.3 s after the pair appeared: no vote
  CHECK(k.state() == lf::KioskState::Trial);
  CHECK(r.sink.rows.empty());
  CHECK(k.select(0));  // choosing "The Same" is a change
  CHECK(k.can_vote());
  CHECK(k.vote());
  REQUIRE(r.sink.rows.size() == 1);
  CHECK(r.sink.rows[0].score == 0);
  r.wait(500);
  k.start();
  CHECK_FALSE(k.has_choice());  // and again for the next pair
  CHECK(k.nudge(-1));           // the first arrow goes one step from the middle
  CHECK(k.score() == -1);
}

TEST_CASE("kiosk: a session's default score is pre-selected only when asked for") {
  Rig r(1, 500, 0);
  auto& k = r.kiosk;
  k.start();
  CHECK(k.has_choice());
  CHECK(k.score() == 0);
  CHECK(k.vote());
}

TEST_CASE("kiosk: the minimum viewing time keeps Vote inactive, with a deadline to redraw") {
  Rig r(1, 500, {}, 2000);
  auto& k = r.kiosk;
  k.start();
  k.select(2);
  CHECK(k.next_deadline() == 2000);
  r.clock.set(1999);
  CHECK_FALSE(k.can_vote());
  CHECK_FALSE(k.vote());
  r.clock.set(2000);
  CHECK(k.tick());  // the screen changes: Vote turns active
  CHECK_FALSE(k.next_deadline());
  CHECK(k.vote());
  CHECK(r.sink.rows.at(0).rt_ms == 2000);
}

TEST_CASE("kiosk: one numbering for the counter and resuming") {
  Rig r;
  // The fixture: one practice pair, then four test presentations.
  CHECK(lf::trial_progress(r.schedule, 0) == "practice 1 / 1");
  CHECK(lf::trial_progress(r.schedule, 1) == "1 / 4");
  CHECK(lf::trial_progress(r.schedule, 3) ==
        "3 / 4");  // a resume at schedule index 3 is test pair 3
  CHECK(lf::trial_progress(r.schedule, 5) == "");
}

TEST_CASE("kiosk: the scale stays in -3..3") {
  Rig r;
  auto& k = r.kiosk;
  k.start();
  for (int i = 0; i < 5; ++i) k.nudge(+1);
  CHECK(k.score() == 3);
  CHECK_FALSE(k.select(4));
  CHECK(k.select(-3));
  CHECK_FALSE(k.nudge(-1));
  k.vote();
  r.wait(500);
  k.start();
  CHECK_FALSE(k.has_choice());
  CHECK(std::string(lf::score_label(-3)) == "Much Worse");
  CHECK(std::string(lf::score_label(0)) == "The Same");
  CHECK(std::string(lf::score_label(3)) == "Much Better");
}

TEST_CASE("kiosk: the interstitial lasts exactly the configured time and ignores input") {
  for (int ms : {500, 250, 0}) {
    Rig r(1, ms);
    auto& k = r.kiosk;
    k.start();
    r.wait(300);
    k.select(1);
    k.vote();
    const int64_t voted = r.clock.now_ms();
    for (int64_t t = voted; t < voted + ms; ++t) {
      r.clock.set(t);
      CHECK_FALSE(k.tick());
      CHECK(k.state() == lf::KioskState::Interstitial);
      CHECK_FALSE(k.select(2));
      CHECK_FALSE(k.nudge(1));
      CHECK_FALSE(k.vote());
      CHECK_FALSE(k.start());
    }
    r.clock.set(voted + ms);
    CHECK(k.tick());
    CHECK(k.state() == lf::KioskState::Trial);
    CHECK(k.shown_at() == voted + ms);
    CHECK_FALSE(k.has_choice());
    CHECK(r.sink.rows.size() == 1);
  }
}

TEST_CASE("kiosk: a failed save holds the session until the vote is saved") {
  Rig r;
  auto& k = r.kiosk;
  k.start();
  k.select(-2);
  r.sink.failing = true;
  k.vote();
  CHECK(k.state() == lf::KioskState::SaveFailed);
  CHECK(k.save_error() == "No space left on device");
  CHECK(k.current()->label == "T1");
  CHECK_FALSE(k.select(1));  // the vote is in flight: no changing it
  CHECK_FALSE(k.vote());
  r.wait(5000);  // automatic retries keep failing
  CHECK(k.state() == lf::KioskState::SaveFailed);
  CHECK(r.sink.rows.empty());
  r.sink.failing = false;
  r.wait(999);
  CHECK(k.state() == lf::KioskState::SaveFailed);  // next automatic retry not yet due
  CHECK(k.retry());                                // a manual retry goes at once
  CHECK(k.state() == lf::KioskState::Interstitial);
  REQUIRE(r.sink.rows.size() == 1);
  CHECK(r.sink.rows[0].score == -2);
  CHECK(r.sink.rows[0].rt_ms == 0);  // the reaction time is the vote's, not the save's
}

TEST_CASE(
    "kiosk: resuming starts at the given trial, the upcoming trial is known for decoding ahead") {
  Rig r(3);
  auto& k = r.kiosk;
  std::vector<std::string> log;
  k.on_change = [&](const lf::Kiosk& kk) {
    const size_t u = kk.upcoming();
    log.push_back(lf::state_name(kk.state()) +
                  (u < kk.schedule().size() ? ":" + kk.schedule()[u].label : ""));
  };
  CHECK(k.schedule()[k.upcoming()].label == "3");
  k.start();
  k.select(1);
  k.vote();
  r.wait(500);
  k.select(1);
  k.vote();
  r.wait(500);
  CHECK(log == std::vector<std::string>{"trial:4", "trial:4", "interstitial:4", "trial", "trial",
                                        "interstitial", "end"});
  CHECK(r.sink.rows.front().trial == "3");
}

TEST_CASE(
    "kiosk: the adaptive design fills each pending trial when it is due, from every vote so far") {
  lf::Session s = [] {
    auto j = lftest::vote_fixture_json();
    j["design"] = "adaptive";
    j["budget"] = 4;
    return lf::parse_session(j, "s.json", "");
  }();
  auto schedule = lf::build_schedule(s, 1, "P1");
  REQUIRE(schedule.size() == 5);  // one practice pair, four pending test trials
  CHECK(schedule[1].pending);
  CHECK(lf::trial_progress(schedule, 2) == "2 / 4");
  // Earlier participants voted p1 ten times (unanimously): p3 is what is least known.
  std::vector<lf::VoteRow> rows;
  for (int k = 0; k < 10; ++k) {
    lf::VoteRow r;
    r.participant = "P0", r.session = "fixture", r.version = 1, r.trial = std::to_string(k + 1);
    r.pair_id = "p1", r.order = k % 2 ? "YX" : "XY", r.score = k % 2 ? -3 : 3;
    rows.push_back(r);
  }
  lf::AdaptiveChooser chooser(s, 1, 7, rows);
  MemorySink sink;
  lf::SimulatedClock clock;
  int calls = 0;
  lf::KioskConfig config{"P1", "fixture", 1, 500, 1000};
  config.choose = [&](const lf::VoteRow* last) {
    ++calls;
    if (last) chooser.add(*last);
    return chooser.next();
  };
  lf::Kiosk k(schedule, 0, sink, clock, config);
  CHECK(calls == 0);  // the practice pair is not chosen
  k.start();
  k.select(1);
  k.vote();
  CHECK(calls == 1);  // chosen as the interstitial begins, so it decodes during it
  REQUIRE_FALSE(k.schedule()[1].pending);
  CHECK(k.schedule()[1].pair_id == "p3");
  CHECK(k.schedule()[1].label == "1");
  CHECK(k.schedule()[1].order == lf::PairOrder::XY);
}
