// The kiosk's screens (members of VoteApp that only draw): start, the pair
// with its scale, the save failure, messages, the end.
#include <imgui.h>

#include <algorithm>
#include <string>

#include "vote/vote_app.hpp"
#include "vote/vote_input.hpp"

namespace lfapp::vote {
namespace {

constexpr ImGuiWindowFlags kPanelFlags =
    ImGuiWindowFlags_NoDecoration | ImGuiWindowFlags_NoBackground | ImGuiWindowFlags_NoMove |
    ImGuiWindowFlags_NoSavedSettings | ImGuiWindowFlags_NoNav |
    ImGuiWindowFlags_NoFocusOnAppearing | ImGuiWindowFlags_NoScrollbar |
    ImGuiWindowFlags_NoScrollWithMouse;

// A window over the rectangle, for laying widgets out.
bool begin_panel(const char* id, ImVec2 pos, ImVec2 size) {
  ImGui::SetNextWindowPos(pos);
  ImGui::SetNextWindowSize(size);
  return ImGui::Begin(id, nullptr, kPanelFlags);
}

void centered_text(const std::string& text, float width) {
  const float w = ImGui::CalcTextSize(text.c_str()).x;
  ImGui::SetCursorPosX(std::max(0.f, (width - w) / 2));
  ImGui::TextUnformatted(text.c_str());
}

void wrapped_text(const std::string& text, float width) {
  ImGui::PushTextWrapPos(ImGui::GetCursorPosX() + width);
  ImGui::TextUnformatted(text.c_str());
  ImGui::PopTextWrapPos();
}

std::string signed_score(int s) {
  return s > 0 ? "+" + std::to_string(s) : std::to_string(s);
}

}  // namespace

void VoteApp::draw_start() {
  const ImVec2 d = ImGui::GetIO().DisplaySize;
  const float scale = d.y / 1080.f;
  const float width = std::min(d.x - 80 * scale, 1200 * scale);
  const lf::Session& s = *prepared_.session;
  const auto& sched = kiosk_.schedule();
  const size_t training =
      size_t(std::count_if(sched.begin(), sched.end(), [](auto& t) { return t.training; }));
  begin_panel("start", ImVec2((d.x - width) / 2, 110 * scale), ImVec2(width, d.y - 110 * scale));
  ImGui::PushFont(fonts_.large);
  centered_text("Picture quality test", width);
  ImGui::PopFont();
  ImGui::Dummy(ImVec2(0, 10 * scale));
  centered_text("Participant " + prepared_.participant + "   \xc2\xb7   Test version " +
                    std::to_string(prepared_.version),
                width);
  if (prepared_.first > 0)
    centered_text("Welcome back: the test continues with pair " +
                      lf::trial_progress(sched, prepared_.first) + ".",
                  width);
  ImGui::Dummy(ImVec2(0, 30 * scale));
  wrapped_text(
      "You will see two pictures of the same scene side by side. Compare the RIGHT picture with "
      "the LEFT "
      "one and rate it on this scale:",
      width);
  ImGui::Dummy(ImVec2(0, 6 * scale));
  for (int v = lf::kMinScore; v <= lf::kMaxScore; ++v) {
    ImGui::SetCursorPosX(width * 0.3f);
    ImGui::Text("%s  (key %d)", (signed_score(v) + "  " + lf::score_label(v)).c_str(),
                v - lf::kMinScore + 1);
  }
  ImGui::Dummy(ImVec2(0, 6 * scale));
  wrapped_text(
      std::string(
          "Choose a level with the mouse, the keys 1 to 7 or the arrow keys, then press Vote (or "
          "Enter); nothing is chosen when a pair appears. "
          "After each vote the screen turns gray for a moment, then the next pair appears.") +
          (s.presentation.min_view_ms > 0 ? " Vote becomes active after a moment of looking."
                                          : "") +
          (training == 0 || prepared_.first >= training ? ""
           : training == 1                              ? " The first pair is for practice."
                           : " The first " + std::to_string(training) + " pairs are for practice."),
      width);
  ImGui::Dummy(ImVec2(0, 30 * scale));
  const ImVec2 button(260 * scale, 70 * scale);
  ImGui::SetCursorPosX((width - button.x) / 2);
  if (ImGui::Button("Start", button)) kiosk_.start();
  remember("start");
  ImGui::End();

  // The operator's line: what runs and how to leave.
  ImGui::PushFont(fonts_.small);
  char seed[24];
  std::snprintf(seed, sizeof seed, "%016llx", (unsigned long long)prepared_.seed);
  const std::string info =
      "Session " + s.name + "  \xc2\xb7  " + std::to_string(sched.size()) + " presentations (" +
      std::to_string(training) + " practice)  \xc2\xb7  shuffle seed " + seed +
      "  \xc2\xb7  operator: " + kQuitChord + " quits (the votes file is named on the terminal)";
  const ImVec2 size = ImGui::CalcTextSize(info.c_str());
  ImGui::GetForegroundDrawList()->AddText(
      ImVec2(std::max(0.f, (d.x - size.x) / 2), d.y - size.y - 16 * scale),
      IM_COL32(30, 30, 30, 255), info.c_str());
  ImGui::PopFont();
}

void VoteApp::draw_pair() {
  const ImVec2 d = ImGui::GetIO().DisplaySize;
  const float scale = d.y / 1080.f;
  // Laid out for the current size; drawn 1:1 when it is the size decoded for.
  const lf::PairLayout L = lf::layout_pair(
      int(d.x), int(d.y), screen_.max_image_height, screen_.panel_height, screen_.margin,
      left_.width(), left_.height(), right_.width(), right_.height(), screen_.gap);
  ImDrawList* bg = ImGui::GetBackgroundDrawList();
  auto image = [&](const lfgl::GlTexture& t, const lf::PixelRect& r) {
    bg->AddImage(t.id(), ImVec2(float(r.x), float(r.y)),
                 ImVec2(float(r.x + r.width), float(r.y + r.height)));
  };
  image(left_, L.left);
  image(right_, L.right);
  const lf::Trial& t = *kiosk_.current();
  if (t.training) {
    const std::string label =
        "Practice pair " + lf::trial_progress(kiosk_.schedule(), kiosk_.index());
    const ImVec2 size = ImGui::CalcTextSize(label.c_str());
    ImGui::GetForegroundDrawList()->AddText(
        ImVec2((d.x - size.x) / 2, std::max(4.f, L.left.y - size.y - 8 * scale)),
        IM_COL32(10, 10, 10, 255), label.c_str());
  }
  const float top = d.y - float(screen_.panel_height);
  if (kiosk_.state() == lf::KioskState::SaveFailed)
    draw_save_failed(top);
  else
    draw_scale(top);
}

void VoteApp::draw_scale(float top) {
  const lf::Trial& t = *kiosk_.current();  // taken first: a click on Vote below moves the kiosk on
  const ImVec2 d = ImGui::GetIO().DisplaySize;
  const float scale = d.y / 1080.f;
  begin_panel("scale", ImVec2(0, top), ImVec2(d.x, d.y - top));
  ImGui::Dummy(ImVec2(0, 12 * scale));
  centered_text("How good is the RIGHT picture compared with the LEFT one?", d.x);
  ImGui::Dummy(ImVec2(0, 8 * scale));
  const float gap = 10 * scale, vote_w = 200 * scale, h = 90 * scale;
  const float cell = std::min(175 * scale, (d.x - 40 * scale - vote_w - 8 * gap) / 7);
  const float total = 7 * cell + 6 * gap + 4 * gap + vote_w;
  const float y = ImGui::GetCursorPosY();
  for (int v = lf::kMinScore; v <= lf::kMaxScore; ++v) {
    const bool selected = kiosk_.has_choice() && kiosk_.score() == v;
    ImGui::SetCursorPos(ImVec2((d.x - total) / 2 + float(v - lf::kMinScore) * (cell + gap), y));
    ImGui::PushStyleColor(ImGuiCol_Button, selected ? ImVec4(0.96f, 0.96f, 0.96f, 1)
                                                    : ImVec4(0.58f, 0.58f, 0.58f, 1));
    ImGui::PushStyleVar(ImGuiStyleVar_FrameBorderSize, selected ? 3 * scale : 0);
    if (ImGui::Button(("##s" + std::to_string(v)).c_str(), ImVec2(cell, h))) kiosk_.select(v);
    remember("score:" + std::to_string(v));
    // Two centred lines: the value, larger, and its label.
    const ImVec2 a = ImGui::GetItemRectMin();
    ImDrawList* dl = ImGui::GetWindowDrawList();
    const std::string value = signed_score(v);
    ImGui::PushFont(fonts_.large);
    const ImVec2 vs = ImGui::CalcTextSize(value.c_str());
    dl->AddText(ImVec2(a.x + (cell - vs.x) / 2, a.y + 4 * scale), IM_COL32(10, 10, 10, 255),
                value.c_str());
    ImGui::PopFont();
    ImGui::PushFont(fonts_.small);
    const ImVec2 ls = ImGui::CalcTextSize(lf::score_label(v));
    dl->AddText(ImVec2(a.x + (cell - ls.x) / 2, a.y + h - ls.y - 8 * scale),
                IM_COL32(10, 10, 10, 255), lf::score_label(v));
    ImGui::PopFont();
    ImGui::PopStyleVar();
    ImGui::PopStyleColor();
  }
  ImGui::SetCursorPos(ImVec2((d.x - total) / 2 + 7 * cell + 10 * gap, y));
  ImGui::PushStyleColor(ImGuiCol_Button, ImVec4(0.25f, 0.25f, 0.25f, 1));
  ImGui::PushStyleColor(ImGuiCol_ButtonHovered, ImVec4(0.32f, 0.32f, 0.32f, 1));
  ImGui::PushStyleColor(ImGuiCol_Text, ImVec4(0.97f, 0.97f, 0.97f, 1));
  // Inactive (and drawn so) until a level is chosen and the minimum viewing time has passed.
  ImGui::BeginDisabled(!kiosk_.can_vote());
  if (ImGui::Button("Vote", ImVec2(vote_w, h))) kiosk_.vote();
  ImGui::EndDisabled();
  remember("vote");
  ImGui::PopStyleColor(3);
  if (!t.training) {
    ImGui::PushFont(fonts_.small);
    const std::string progress = lf::trial_progress(kiosk_.schedule(), kiosk_.index());
    ImGui::SetCursorPos(
        ImVec2(d.x - ImGui::CalcTextSize(progress.c_str()).x - 24 * scale, y + h + 14 * scale));
    ImGui::TextUnformatted(progress.c_str());
    ImGui::PopFont();
  }
  ImGui::End();
}

void VoteApp::draw_save_failed(float top) {
  const ImVec2 d = ImGui::GetIO().DisplaySize;
  const float scale = d.y / 1080.f;
  ImGui::GetBackgroundDrawList()->AddRectFilled(ImVec2(0, top), d, IM_COL32(170, 40, 40, 255));
  begin_panel("save-failed", ImVec2(0, top), ImVec2(d.x, d.y - top));
  ImGui::PushStyleColor(ImGuiCol_Text, ImVec4(1, 1, 1, 1));
  ImGui::Dummy(ImVec2(0, 12 * scale));
  centered_text("Your vote could not be saved yet. Please call the operator.", d.x);
  ImGui::PushFont(fonts_.small);
  centered_text(
      "Writing the votes file failed: " + kiosk_.save_error() + " (the terminal names the file).",
      d.x);
  centered_text("The vote is kept and retried every second; the test goes on once it is saved.",
                d.x);
  ImGui::PopFont();
  ImGui::PopStyleColor();
  ImGui::Dummy(ImVec2(0, 6 * scale));
  const ImVec2 button(260 * scale, 56 * scale);
  ImGui::SetCursorPosX((d.x - button.x) / 2);
  if (ImGui::Button("Retry now", button)) kiosk_.retry();
  remember("retry");
  ImGui::End();
}

void VoteApp::draw_message(const char* title, const std::string& text, const char* button_label,
                           const char* widget) {
  const ImVec2 d = ImGui::GetIO().DisplaySize;
  const float scale = d.y / 1080.f;
  begin_panel("message", ImVec2(0, d.y * 0.33f), ImVec2(d.x, d.y * 0.6f));
  ImGui::PushFont(fonts_.large);
  centered_text(title, d.x);
  ImGui::PopFont();
  ImGui::Dummy(ImVec2(0, 16 * scale));
  centered_text(text, d.x);
  if (button_label) {
    ImGui::Dummy(ImVec2(0, 30 * scale));
    const ImVec2 button(260 * scale, 70 * scale);
    ImGui::SetCursorPosX((d.x - button.x) / 2);
    if (ImGui::Button(button_label, button)) kiosk_.start();
    remember(widget);
  }
  ImGui::End();
}

void VoteApp::draw_end() {
  draw_message("Thank you!", "The test is finished. Please call the operator.", nullptr, "");
  const ImVec2 d = ImGui::GetIO().DisplaySize;
  ImGui::PushFont(fonts_.small);
  const std::string info = std::to_string(votes_saved_) +
                           " votes saved in this run (the terminal names the file)" +
                           "  \xc2\xb7  operator: " + kQuitChord + " closes";
  const ImVec2 size = ImGui::CalcTextSize(info.c_str());
  ImGui::GetForegroundDrawList()->AddText(ImVec2((d.x - size.x) / 2, d.y - size.y - 16),
                                          IM_COL32(30, 30, 30, 255), info.c_str());
  ImGui::PopFont();
}

}  // namespace lfapp::vote
