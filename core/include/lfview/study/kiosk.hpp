#pragma once
// The voting kiosk as a state machine, free of GL and of real time: the screens
// (app/vote/) draw its state and feed it inputs, tests drive it with a
// simulated clock. Start -> [training trials -> TrainingDone] -> test trials
// -> End; after every vote the vote is saved (SaveFailed until it is), then
// an Interstitial of uniform mid-gray during which input is ignored.
#include <algorithm>
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "lfview/study/schedule.hpp"
#include "lfview/study/votes_file.hpp"

namespace lf {

enum class KioskState { Start, Trial, SaveFailed, Interstitial, TrainingDone, End };
std::string state_name(KioskState state);

inline constexpr int kMinScore = -3, kMaxScore = 3;
// The seven-level scale of thesis table 1, index score + 3.
const char* score_label(int score);

// Time as the kiosk sees it: a monotonic clock for deadlines and reaction
// times, and the wall clock for the votes' time_utc.
class Clock {
 public:
  virtual ~Clock() = default;
  virtual int64_t now_ms() const = 0;
  virtual int64_t utc_ms() const = 0;
};

// The real clocks.
class SystemClock final : public Clock {
 public:
  int64_t now_ms() const override;
  int64_t utc_ms() const override;
};

// A clock that only moves when told to (tests, scripted sessions).
class SimulatedClock final : public Clock {
 public:
  explicit SimulatedClock(int64_t utc_start_ms = 946684800000 /* 2000-01-01T00:00:00Z */)
      : utc0_(utc_start_ms) {}
  int64_t now_ms() const override { return t_; }
  int64_t utc_ms() const override { return utc0_ + t_; }
  void advance(int64_t ms) { t_ += ms; }
  void set(int64_t t) { t_ = t; }

 private:
  int64_t t_ = 0, utc0_;
};

struct KioskConfig {
  std::string participant, session;
  int version = 1;
  int interstitial_ms = 500;
  int retry_ms = 1000;  // automatic retry of a failed save
  // The scale starts with nothing selected and Vote waits for a choice; a
  // session may ask for a pre-selected level instead (presentation.default_score).
  std::optional<int> default_score;
  int min_view_ms = 0;  // Vote waits until the pair has been shown this long
  // Adaptive design: fills a pending trial when it is due (at the start, or
  // right after the previous vote is saved, so the choice and the decode
  // happen during the interstitial); gets the vote just saved, or nullptr.
  std::function<Trial(const VoteRow* last_vote)> choose;
};

// "3 / 10" for test trial 3 of 10, "practice 1 / 2" for a training trial: the
// one numbering of the counter, the resume message and the operator's terminal.
std::string trial_progress(const std::vector<Trial>& schedule, size_t index);

class Kiosk {
 public:
  // Runs `schedule` from trial `first` (resuming), saving through `sink`.
  Kiosk(std::vector<Trial> schedule, size_t first, VoteSink& sink, const Clock& clock,
        KioskConfig config);

  // Inputs. Each returns true when it changed something; an input the current
  // state does not take (any input during the interstitial) returns false.
  bool start();            // leave the Start or TrainingDone screen
  bool select(int score);  // -3..3
  bool nudge(int delta);   // one step left (-1) or right (+1), clamped; from no choice: -1 or +1
  bool vote();             // record the selected score (nothing happens before a choice)
  bool retry();            // SaveFailed: try to save again now
  // Acts on a deadline that has passed (end of the interstitial, automatic
  // retry). Call it whenever the clock reaches next_deadline().
  bool tick();
  std::optional<int64_t> next_deadline() const;

  KioskState state() const { return state_; }
  int score() const { return score_; }  // meaningful when has_choice()
  bool has_choice() const { return chosen_; }
  // Whether Vote (or Enter) records now: a level is chosen and the minimum
  // viewing time has passed.
  bool can_vote() const;
  size_t index() const { return index_; }  // trial shown, or next to show
  const std::vector<Trial>& schedule() const { return schedule_; }
  // The trial on screen in Trial and SaveFailed; nullptr otherwise.
  const Trial* current() const;
  // The index of the next trial not yet on screen (what to decode ahead), or
  // schedule().size() when there is none.
  size_t upcoming() const { return std::min(schedule_.size(), current() ? index_ + 1 : index_); }
  int64_t shown_at() const { return shown_at_; }
  const std::string& save_error() const { return sink_.error(); }
  const KioskConfig& config() const { return config_; }

  // Called after every state change (to decode ahead, log, redraw).
  std::function<void(const Kiosk&)> on_change;

 private:
  void show(size_t index);
  void choose_due(const VoteRow* last_vote);
  void begin_interstitial();
  void set_state(KioskState s);
  VoteRow make_row() const;

  std::vector<Trial> schedule_;
  size_t index_ = 0;
  VoteSink& sink_;
  const Clock& clock_;
  KioskConfig config_;
  KioskState state_ = KioskState::Start;
  int score_ = 0;
  bool chosen_ = false;
  bool view_time_reached_ = true;
  VoteRow last_row_;
  int64_t shown_at_ = 0, deadline_ = 0;
};

}  // namespace lf
