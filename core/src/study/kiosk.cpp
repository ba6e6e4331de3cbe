#include "lfview/study/kiosk.hpp"

#include <algorithm>
#include <chrono>

namespace lf {

std::string state_name(KioskState s) {
  switch (s) {
    case KioskState::Start:
      return "start";
    case KioskState::Trial:
      return "trial";
    case KioskState::SaveFailed:
      return "save-failed";
    case KioskState::Interstitial:
      return "interstitial";
    case KioskState::TrainingDone:
      return "training-done";
    case KioskState::End:
      return "end";
  }
  return "?";
}

const char* score_label(int score) {
  static const char* labels[] = {"Much Worse",      "Worse",  "Slightly Worse", "The Same",
                                 "Slightly Better", "Better", "Much Better"};
  return labels[std::clamp(score, kMinScore, kMaxScore) - kMinScore];
}

int64_t SystemClock::now_ms() const {
  using namespace std::chrono;
  return duration_cast<milliseconds>(steady_clock::now().time_since_epoch()).count();
}

int64_t SystemClock::utc_ms() const {
  using namespace std::chrono;
  return duration_cast<milliseconds>(system_clock::now().time_since_epoch()).count();
}

Kiosk::Kiosk(std::vector<Trial> schedule, size_t first, VoteSink& sink, const Clock& clock,
             KioskConfig config)
    : schedule_(std::move(schedule)),
      index_(std::min(first, schedule_.size())),
      sink_(sink),
      clock_(clock),
      config_(std::move(config)) {
  choose_due(nullptr);
}

void Kiosk::choose_due(const VoteRow* last_vote) {
  if (index_ >= schedule_.size() || !schedule_[index_].pending || !config_.choose) return;
  Trial chosen = config_.choose(last_vote);
  chosen.number = schedule_[index_].number;
  chosen.label = schedule_[index_].label;
  chosen.training = false;
  chosen.pending = false;
  schedule_[index_] = std::move(chosen);
}

const Trial* Kiosk::current() const {
  const bool on_screen = state_ == KioskState::Trial || state_ == KioskState::SaveFailed;
  return on_screen ? &schedule_[index_] : nullptr;
}

void Kiosk::set_state(KioskState s) {
  state_ = s;
  if (on_change) on_change(*this);
}

std::string trial_progress(const std::vector<Trial>& schedule, size_t index) {
  if (index >= schedule.size()) return "";
  const Trial& t = schedule[index];
  const auto n = std::count_if(schedule.begin(), schedule.end(),
                               [&](const Trial& x) { return x.training == t.training; });
  return std::string(t.training ? "practice " : "") + std::to_string(t.number) + " / " +
         std::to_string(n);
}

void Kiosk::show(size_t index) {
  index_ = index;
  // A vote is an explicit choice: nothing is selected when a pair appears,
  // unless the session asks for a default.
  chosen_ = config_.default_score.has_value();
  score_ = config_.default_score.value_or(0);
  view_time_reached_ = config_.min_view_ms <= 0;
  shown_at_ = clock_.now_ms();
  set_state(KioskState::Trial);
}

bool Kiosk::start() {
  if (state_ != KioskState::Start && state_ != KioskState::TrainingDone) return false;
  if (index_ >= schedule_.size())
    set_state(KioskState::End);
  else
    show(index_);
  return true;
}

bool Kiosk::select(int score) {
  if (state_ != KioskState::Trial || score < kMinScore || score > kMaxScore) return false;
  const bool changed = score != score_ || !chosen_;
  score_ = score;
  chosen_ = true;
  if (changed && on_change) on_change(*this);
  return changed;
}

bool Kiosk::nudge(int delta) {
  if (state_ != KioskState::Trial) return false;
  if (!chosen_) return select(delta < 0 ? -1 : 1);
  return select(std::clamp(score_ + delta, kMinScore, kMaxScore));
}

bool Kiosk::can_vote() const {
  return state_ == KioskState::Trial && chosen_ &&
         clock_.now_ms() - shown_at_ >= config_.min_view_ms;
}

VoteRow Kiosk::make_row() const {
  const Trial& t = schedule_[index_];
  VoteRow r;
  r.participant = config_.participant;
  r.session = config_.session;
  r.version = config_.version;
  r.trial = t.label;
  r.pair_id = t.pair_id;
  r.order = order_name(t.order);
  r.left = t.left->path;
  r.right = t.right->path;
  r.score = score_;
  r.rt_ms = std::max<int64_t>(0, clock_.now_ms() - shown_at_);
  r.time_utc = format_utc(clock_.utc_ms());
  return r;
}

bool Kiosk::vote() {
  if (!can_vote()) return false;
  last_row_ = make_row();
  if (sink_.save(last_row_)) {
    begin_interstitial();
  } else {
    deadline_ = clock_.now_ms() + config_.retry_ms;
    set_state(KioskState::SaveFailed);
  }
  return true;
}

bool Kiosk::retry() {
  if (state_ != KioskState::SaveFailed) return false;
  if (sink_.retry()) {
    begin_interstitial();
  } else {
    deadline_ = clock_.now_ms() + config_.retry_ms;
    if (on_change) on_change(*this);  // the message may have changed
  }
  return true;
}

void Kiosk::begin_interstitial() {
  ++index_;
  choose_due(&last_row_);
  deadline_ = clock_.now_ms() + config_.interstitial_ms;
  set_state(KioskState::Interstitial);
}

std::optional<int64_t> Kiosk::next_deadline() const {
  if (state_ == KioskState::Interstitial || state_ == KioskState::SaveFailed) return deadline_;
  // The Vote button becomes active: the screen must be drawn again then.
  if (state_ == KioskState::Trial && clock_.now_ms() < shown_at_ + config_.min_view_ms)
    return shown_at_ + config_.min_view_ms;
  return std::nullopt;
}

bool Kiosk::tick() {
  if (state_ == KioskState::Trial) {
    // The end of the minimum viewing time changes what the screen shows.
    const int64_t ready = shown_at_ + config_.min_view_ms;
    if (config_.min_view_ms > 0 && clock_.now_ms() >= ready && !view_time_reached_) {
      view_time_reached_ = true;
      if (on_change) on_change(*this);
      return true;
    }
    return false;
  }
  if (clock_.now_ms() < deadline_) return false;
  if (state_ == KioskState::SaveFailed) return retry();
  if (state_ != KioskState::Interstitial) return false;
  if (index_ >= schedule_.size())
    set_state(KioskState::End);
  else if (schedule_[index_ - 1].training && !schedule_[index_].training)
    set_state(KioskState::TrainingDone);
  else
    show(index_);
  return true;
}

}  // namespace lf
