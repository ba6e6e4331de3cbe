#pragma once
// The voting kiosk on screen: the Kiosk state machine, decoding ahead, the
// pair's textures and the ImGui screens, one frame at a time. The window loop
// and the scripted headless runner both drive it; it reads keys and the mouse
// from ImGui, so both go through the same input path.
#include <cstdio>
#include <map>
#include <optional>
#include <string>

#include "gl/gl_texture.hpp"
#include "lfview/study/kiosk.hpp"
#include "lfview/study/prefetch.hpp"
#include "lfview/study/vote_session.hpp"
#include "vote/vote_style.hpp"

namespace lfapp::vote {

class VoteApp {
 public:
  // `prepared` must have its votes file open; `trace` (may be null) gets one
  // line per state change, for scripted runs.
  VoteApp(lf::PreparedVote& prepared, const lf::Clock& clock, const lf::ScreenGeometry& screen,
          int interstitial_ms, std::FILE* trace);

  // One frame's UI, between ImGuiDriver::begin_frame and end_frame.
  void frame();
  // Acts on passed deadlines without drawing (the runner calls it when the
  // simulated clock reaches next_deadline()).
  void tick() { kiosk_.tick(); }

  lf::Kiosk& kiosk() { return kiosk_; }
  const lf::Kiosk& kiosk() const { return kiosk_; }
  bool quit_requested() const { return quit_; }
  std::optional<int64_t> next_deadline() const { return kiosk_.next_deadline(); }
  // True while the next pair is still decoding during the interstitial: the
  // window loop should draw again soon rather than wait for input.
  bool waiting_for_decode() const { return waiting_for_decode_; }
  // Where the clickable widgets were drawn in the last frame: "start",
  // "continue", "vote", "retry", "score:-3" .. "score:3".
  const std::map<std::string, lf::PixelRect>& widgets() const { return widgets_; }
  int votes_saved() const { return votes_saved_; }
  // Scripted runs: blocks until the pair to show next has been decoded, as
  // real time would pass during the start screen or the interstitial.
  void wait_for_decode();

 private:
  void on_change();
  void handle_keys();
  void prepare_textures();
  void draw_start();
  void draw_pair();
  void draw_scale(float top);
  void draw_save_failed(float top);
  void draw_message(const char* title, const std::string& text, const char* button,
                    const char* widget);
  void draw_end();
  void remember(const std::string& name);

  lf::PreparedVote& prepared_;
  const lf::Clock& clock_;
  lf::ScreenGeometry screen_;
  lf::Kiosk kiosk_;
  lf::PairPrefetcher prefetch_;
  std::FILE* trace_;
  KioskFonts fonts_;
  lfgl::GlTexture left_, right_;
  size_t textures_for_ = size_t(-1);  // trial index of the uploaded pair
  bool waiting_for_decode_ = false;
  lf::KioskState last_state_ = lf::KioskState::Start;        // for the trace
  lf::KioskState last_error_state_ = lf::KioskState::Start;  // for the terminal's save-failure line
  bool quit_ = false;
  int votes_saved_ = 0;
  std::map<std::string, lf::PixelRect> widgets_;
};

}  // namespace lfapp::vote
