#include "vote/vote_app.hpp"

#include <imgui.h>

#include <chrono>
#include <cmath>
#include <thread>

#include "vote/vote_input.hpp"

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>  // key codes

namespace lfapp::vote {

VoteApp::VoteApp(lf::PreparedVote& p, const lf::Clock& clock, const lf::ScreenGeometry& screen,
                 int interstitial_ms, std::FILE* trace)
    : prepared_(p),
      clock_(clock),
      screen_(screen),
      kiosk_(
          p.schedule, p.first, *p.votes, clock,
          {p.participant, p.session->name, p.version, interstitial_ms, /*retry_ms=*/1000,
           p.session->presentation.default_score, p.session->presentation.min_view_ms,
           p.chooser ? std::function<lf::Trial(const lf::VoteRow*)>([&p](const lf::VoteRow* last) {
             if (last) p.chooser->add(*last);
             return p.chooser->next();
           })
                     : nullptr}),
      prefetch_([this](size_t i) { return lf::decode_pair(kiosk_.schedule()[i], screen_); }),
      trace_(trace) {
  // The panel under the images and the margins grow with the screen.
  screen_.panel_height = int(220.f * screen.height / 1080.f);
  screen_.margin = int(16.f * screen.height / 1080.f);
  screen_.gap = int(std::lround(p.session->presentation.gap_px * screen.height / 1080.0));
  fonts_ = load_kiosk_fonts(screen.height);
  apply_kiosk_style(screen.height / 1080.f);
  kiosk_.on_change = [this](const lf::Kiosk&) { on_change(); };
  if (kiosk_.upcoming() < kiosk_.schedule().size() && !kiosk_.schedule()[kiosk_.upcoming()].pending)
    prefetch_.request(kiosk_.upcoming());  // the first pair decodes while the start screen shows
  if (trace_)
    std::fprintf(trace_,
                 "t=%lld state=start participant=%s version=%d first=%zu trials=%zu resume=\"%s\" "
                 "seed=0x%016llx\n",
                 (long long)clock_.now_ms(), p.participant.c_str(), p.version, p.first + 1,
                 p.schedule.size(), lf::trial_progress(p.schedule, p.first).c_str(),
                 (unsigned long long)p.seed);
}

// Decode the next pair as soon as the current one is known, and log.
void VoteApp::on_change() {
  const lf::Kiosk& k = kiosk_;
  if (k.upcoming() < k.schedule().size() && !k.schedule()[k.upcoming()].pending)
    prefetch_.request(k.upcoming());
  if (k.state() == lf::KioskState::Interstitial) ++votes_saved_;
  // Operator information (the file) goes to the terminal, not the participant's screen.
  if (k.state() == lf::KioskState::SaveFailed && last_error_state_ != lf::KioskState::SaveFailed)
    std::fprintf(stderr, "lfview vote: cannot save a vote to %s: %s; retrying every second\n",
                 prepared_.votes_path.c_str(), k.save_error().c_str());
  last_error_state_ = k.state();
  if (!trace_) return;
  const bool selecting = k.state() == lf::KioskState::Trial && last_state_ == lf::KioskState::Trial;
  last_state_ = k.state();
  if (selecting) {
    // A choice, or the end of the minimum viewing time (the Vote button turns active).
    std::fprintf(trace_, "t=%lld select score=%s vote=%s\n", (long long)clock_.now_ms(),
                 k.has_choice() ? std::to_string(k.score()).c_str() : "none",
                 k.can_vote() ? "enabled" : "disabled");
    std::fflush(trace_);
    return;
  }
  std::fprintf(trace_, "t=%lld state=%s", (long long)clock_.now_ms(),
               lf::state_name(k.state()).c_str());
  if (const lf::Trial* t = k.current()) {
    std::fprintf(trace_, " trial=%s pair=%s order=%s", t->label.c_str(), t->pair_id.c_str(),
                 lf::order_name(t->order).c_str());
    if (k.state() == lf::KioskState::Trial)
      std::fprintf(trace_, " preloaded=%s progress=\"%s\" choice=%s",
                   textures_for_ == k.index() ? "yes" : "no",
                   lf::trial_progress(k.schedule(), k.index()).c_str(),
                   k.has_choice() ? std::to_string(k.score()).c_str() : "none");
    if (k.state() == lf::KioskState::SaveFailed)
      std::fprintf(trace_, " error=\"%s\"", k.save_error().c_str());
  }
  if (k.state() == lf::KioskState::Interstitial) std::fprintf(trace_, " saved=%d", votes_saved_);
  std::fprintf(trace_, "\n");
  std::fflush(trace_);
}

void VoteApp::handle_keys() {
  static const int keys[] = {GLFW_KEY_1,     GLFW_KEY_2,        GLFW_KEY_3,    GLFW_KEY_4,
                             GLFW_KEY_5,     GLFW_KEY_6,        GLFW_KEY_7,    GLFW_KEY_KP_1,
                             GLFW_KEY_KP_2,  GLFW_KEY_KP_3,     GLFW_KEY_KP_4, GLFW_KEY_KP_5,
                             GLFW_KEY_KP_6,  GLFW_KEY_KP_7,     GLFW_KEY_LEFT, GLFW_KEY_RIGHT,
                             GLFW_KEY_ENTER, GLFW_KEY_KP_ENTER, GLFW_KEY_Q};
  const ImGuiIO& io = ImGui::GetIO();
  for (int key : keys) {
    if (!ImGui::IsKeyPressed(key, /*repeat=*/key == GLFW_KEY_LEFT || key == GLFW_KEY_RIGHT))
      continue;
    const Command c = command_for_key({key, io.KeyCtrl, io.KeyShift, io.KeyAlt}, kiosk_.state());
    if (c.action == Action::Quit)
      quit_ = true;
    else
      apply(kiosk_, c);
  }
}

// Uploads the pair to show next while it is not on screen (start screen,
// interstitial), so that the pair appears without waiting.
void VoteApp::prepare_textures() {
  waiting_for_decode_ = false;
  const bool on_screen = kiosk_.current() != nullptr;
  const size_t want = on_screen ? kiosk_.index() : kiosk_.upcoming();
  if (want >= kiosk_.schedule().size() || want == textures_for_ || kiosk_.schedule()[want].pending)
    return;
  if (!on_screen && !prefetch_.ready(want)) {
    waiting_for_decode_ = true;  // keep the gray frame on time; try again next frame
    return;
  }
  const lf::DecodedPair d = prefetch_.take(want);  // waits only if the pair is already due
  left_.upload(d.left);
  right_.upload(d.right);
  textures_for_ = want;
}

void VoteApp::wait_for_decode() {
  const size_t next = kiosk_.upcoming();
  if (kiosk_.current() || next >= kiosk_.schedule().size() || next == textures_for_ ||
      !prefetch_.requested(next))
    return;
  while (!prefetch_.ready(next)) std::this_thread::sleep_for(std::chrono::milliseconds(1));
}

void VoteApp::frame() {
  widgets_.clear();
  kiosk_.tick();
  handle_keys();
  kiosk_.tick();  // a zero-length interstitial ends at once
  prepare_textures();
  const ImGuiIO& io = ImGui::GetIO();
  ImGui::GetBackgroundDrawList()->AddRectFilled(ImVec2(0, 0), io.DisplaySize,
                                                IM_COL32(kMidGray, kMidGray, kMidGray, 255));
  switch (kiosk_.state()) {
    case lf::KioskState::Start:
      draw_start();
      break;
    case lf::KioskState::Trial:
    case lf::KioskState::SaveFailed:
      draw_pair();
      break;
    case lf::KioskState::Interstitial:
      break;  // uniform mid-gray, nothing else
    case lf::KioskState::TrainingDone:
      draw_message("The practice is over", "The test begins now. It works in the same way.",
                   "Continue", "continue");
      break;
    case lf::KioskState::End:
      draw_end();
      break;
  }
  // A click on Vote lands while the pair is being drawn: cover this frame
  // too, so the screen turns gray on the frame of the vote.
  if (kiosk_.state() == lf::KioskState::Interstitial)
    ImGui::GetForegroundDrawList()->AddRectFilled(ImVec2(0, 0), io.DisplaySize,
                                                  IM_COL32(kMidGray, kMidGray, kMidGray, 255));
}

void VoteApp::remember(const std::string& name) {
  const ImVec2 a = ImGui::GetItemRectMin(), b = ImGui::GetItemRectMax();
  widgets_[name] = {int(a.x), int(a.y), int(b.x - a.x), int(b.y - a.y)};
}

}  // namespace lfapp::vote
