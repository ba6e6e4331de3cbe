// The frame layout (thesis 4.2.1): toolbar on top, light fields on the left,
// tabs in the centre, parameters on the right, status bar at the bottom; and
// the keyboard shortcuts.
#define GLFW_INCLUDE_NONE  // key codes only
#include <GLFW/glfw3.h>
#include <imgui.h>
#include <imgui_stdlib.h>

#include <cstdio>

#include "lfview/util/error.hpp"
#include "lfview/view/mi_lookup.hpp"
#include "viewer/viewer.hpp"

namespace lfapp {
namespace {

constexpr float kToolbarH = 30, kStatusH = 24, kLeftW = 210, kRightW = 270;
constexpr ImGuiWindowFlags kPanel = ImGuiWindowFlags_NoDecoration | ImGuiWindowFlags_NoMove |
                                    ImGuiWindowFlags_NoSavedSettings |
                                    ImGuiWindowFlags_NoBringToFrontOnFocus;

bool begin_panel(const char* name, float x, float y, float w, float h, ImGuiWindowFlags extra = 0) {
  ImGui::SetNextWindowPos(ImVec2(x, y));
  ImGui::SetNextWindowSize(ImVec2(w, h));
  return ImGui::Begin(name, nullptr, kPanel | extra);
}

}  // namespace

void Viewer::draw() {
  request_renders();  // changes made since the last frame (a script's, a load's) start now
  wait_for_fresh_renders();
  collect_results();
  request_renders();
  const ImVec2 ds = ImGui::GetIO().DisplaySize;
  if (fullscreen_) {
    ImGui::PushStyleVar(ImGuiStyleVar_WindowPadding, ImVec2(0, 0));
    begin_panel("##view_full", 0, 0, ds.x, ds.y);
    ImGui::PopStyleVar();
    draw_view(0, 0, ds.x, ds.y);
    ImGui::End();
  } else {
    if (begin_panel("##toolbar", 0, 0, ds.x, kToolbarH)) draw_toolbar();
    ImGui::End();
    const float mid_h = ds.y - kToolbarH - kStatusH;
    if (begin_panel("##files", 0, kToolbarH, kLeftW, mid_h)) draw_file_panel();
    ImGui::End();
    if (begin_panel("##params", ds.x - kRightW, kToolbarH, kRightW, mid_h)) draw_param_panel();
    ImGui::End();
    ImGui::PushStyleVar(ImGuiStyleVar_WindowPadding, ImVec2(4, 4));
    if (begin_panel("##centre", kLeftW, kToolbarH, ds.x - kLeftW - kRightW, mid_h)) draw_centre();
    ImGui::End();
    ImGui::PopStyleVar();
    ImGui::PushStyleVar(ImGuiStyleVar_WindowPadding, ImVec2(8, 4));
    if (begin_panel("##status", 0, ds.y - kStatusH, ds.x, kStatusH))
      ImGui::TextUnformatted(status_text().c_str());
    ImGui::End();
    ImGui::PopStyleVar();
  }
  handle_keys();
  request_renders();  // changes made in this frame start rendering now
}

void Viewer::draw_toolbar() {
  if (ImGui::Button("Fit (F)")) fit();
  ImGui::SameLine();
  if (ImGui::Button("1:1 (1)")) zoom_to(1);
  ImGui::SameLine();
  ImGui::Checkbox("Grid (G)", &show_grid_);
  ImGui::SameLine();
  ImGui::Checkbox("A/B compare (C)", &compare_);
  if (compare_) {
    ImGui::SameLine();
    ImGui::Text("A: %s  vs  B:", tab_label(tab_));
    ImGui::SameLine();
    ImGui::SetNextItemWidth(110);
    if (ImGui::BeginCombo("##compare_b", tab_label(compare_tab_))) {
      for (int i = 0; i < kTabCount; ++i)
        if (Tab(i) != tab_ && ImGui::Selectable(tab_label(Tab(i)), Tab(i) == compare_tab_))
          compare_tab_ = Tab(i);
      ImGui::EndCombo();
    }
  }
  if (is_all_in_focus(tab_)) {
    ImGui::SameLine();
    ImGui::Checkbox("Depth map (D)", &show_depth_);
  }
  if (tab_ == Tab::Depth) {
    ImGui::SameLine();
    ImGui::Checkbox("Confidence (robust)", &show_confidence_);
  }
  ImGui::SameLine();
  if (ImGui::Button("Full screen (F11)")) set_fullscreen(true);
  if (!message_.empty()) {
    ImGui::SameLine();
    ImGui::TextDisabled("%s", message_.c_str());
  }
}

void Viewer::open_from_ui(const std::string& path) {
  if (path.empty()) return;
  lf::LightFieldSource s;
  s.path = path;
  if (path != "demo") {  // empty fields: the camera file beside the image
    s.pitch = pitch_input_;
    s.origin = origin_input_;
    if (flip_input_) s.flip = true;
  }
  add_source(s, true);
}

void Viewer::set_open_field(const std::string& key, const std::string& value) {
  if (key == "path") {
    path_input_ = value;
  } else if (key == "mi") {
    pitch_input_ = value;
  } else if (key == "offset") {
    origin_input_ = value;
  } else if (key == "flip") {
    if (value != "on" && value != "off")
      throw lf::InputError("open-field flip '" + value + "': expected on or off");
    flip_input_ = value == "on";
  } else {
    throw lf::InputError("open-field " + key + ": valid: path, mi, offset, flip");
  }
}

void Viewer::open_from_panel() {
  if (path_input_.empty()) throw lf::InputError("open: the Open panel's path is empty");
  open_from_ui(path_input_);
  path_input_.clear();
}

void Viewer::drop_files(const std::vector<std::string>& paths) {
  for (const std::string& p : paths) open_from_ui(p);
}

void Viewer::draw_file_panel() {
  ImGui::TextUnformatted("Light fields");
  ImGui::Separator();
  for (int i = 0; i < int(entries_.size()); ++i) {
    const LightFieldEntry& e = entries_[i];
    const char* state = e.state == LightFieldEntry::State::Loading    ? " (loading)"
                        : e.state == LightFieldEntry::State::Failed   ? " (failed)"
                        : e.state == LightFieldEntry::State::Unloaded ? " (not loaded)"
                                                                      : "";
    std::string label = e.label + state + "##lf" + std::to_string(i);
    if (ImGui::Selectable(label.c_str(), i == selected_)) select(i);
    if (e.state == LightFieldEntry::State::Failed && ImGui::IsItemHovered())
      ImGui::SetTooltip("%s", e.error.c_str());
  }
  ImGui::Spacing();
  ImGui::Separator();
  ImGui::TextUnformatted("Open a path, or drop files");
  ImGui::SetNextItemWidth(-1);
  const bool enter = ImGui::InputText("##path", &path_input_, ImGuiInputTextFlags_EnterReturnsTrue);
  ImGui::TextUnformatted("MI pitch");
  ImGui::SameLine(70);
  ImGui::SetNextItemWidth(-1);
  ImGui::InputText("##pitch", &pitch_input_);
  ImGui::TextUnformatted("Origin");
  ImGui::SameLine(70);
  ImGui::SetNextItemWidth(-1);
  ImGui::InputText("##origin", &origin_input_);
  ImGui::Checkbox("Flip 180 deg", &flip_input_);
  ImGui::SameLine();
  if ((ImGui::Button("Open") || enter) && !path_input_.empty()) open_from_panel();
  ImGui::PushStyleColor(ImGuiCol_Text, ImGui::GetStyleColorVec4(ImGuiCol_TextDisabled));
  ImGui::TextWrapped("Pitch P or PxQ, origin X,Y pixels; empty: the image's NAME.camera.json");
  ImGui::PopStyleColor();
}

void Viewer::save_from_ui() {
  try {
    save(save_input_);
  } catch (const lf::InputError& e) {
    message_ = e.what();
  }
}

void Viewer::handle_keys() {
  const ImGuiIO& io = ImGui::GetIO();
  if (io.WantTextInput) return;
  auto pressed = [](int key) { return ImGui::IsKeyPressed(key, false); };
  if (io.KeyCtrl && pressed(GLFW_KEY_S)) save_from_ui();
  if (io.KeyCtrl || io.KeyAlt) return;
  if (pressed(GLFW_KEY_F)) fit();
  if (pressed(GLFW_KEY_1) || pressed(GLFW_KEY_KP_1)) zoom_to(1);
  if (pressed(GLFW_KEY_G)) show_grid_ = !show_grid_;
  if (pressed(GLFW_KEY_C)) compare_ = !compare_;
  if (pressed(GLFW_KEY_D) && is_all_in_focus(tab_)) show_depth_ = !show_depth_;
  if (pressed(GLFW_KEY_F11)) set_fullscreen(!fullscreen_);
  if (pressed(GLFW_KEY_ESCAPE) && fullscreen_) set_fullscreen(false);
  if (pressed(GLFW_KEY_RIGHT_BRACKET)) set_tab(Tab((int(tab_) + 1) % kTabCount));
  if (pressed(GLFW_KEY_LEFT_BRACKET)) set_tab(Tab((int(tab_) + kTabCount - 1) % kTabCount));
  const lf::Vec2 centre{view_size_.x / 2, view_size_.y / 2};
  auto zoom_by = [&](double f) {
    view_ = lf::zoom_about(view_, centre, view_.zoom * f, view_.zoom / 1e6, view_.zoom * 1e6);
    fit_mode_ = false;
  };
  if (pressed(GLFW_KEY_EQUAL) || pressed(GLFW_KEY_KP_ADD)) zoom_by(1.25);
  if (pressed(GLFW_KEY_MINUS) || pressed(GLFW_KEY_KP_SUBTRACT)) zoom_by(0.8);
}

std::string Viewer::status_text() const {
  const LightFieldEntry* e = current();
  if (!e) return "no light field";
  if (e->state == LightFieldEntry::State::Loading) return "loading " + e->label + " ...";
  if (e->state == LightFieldEntry::State::Failed) return e->error;
  if (!e->lf) return e->label;
  const Tab t = hover_.active ? hover_.tab : tab_;
  const Placed p = placed(t);
  char buf[512];
  std::string s = tab_label(t);
  if (renders_image(t) && !results_[int(t)].error.empty())
    return s + ": " + results_[int(t)].error;  // every failure reaches the status bar
  if (p.width > 0) {
    std::snprintf(buf, sizeof buf, "  %d x %d px   zoom %.3gx", p.width, p.height,
                  lf::pixel_zoom(view_, p.placement));
    s += buf;
  }
  if (hover_.active && p.width > 0) {
    const int x = hover_.pixel.x, y = hover_.pixel.y;
    std::snprintf(buf, sizeof buf, "   x %d  y %d", x, y);
    s += buf;
    const bool inside = x >= 0 && y >= 0 && x < p.width && y < p.height;
    const lf::LensletGrid& g = e->lf->grid;
    if (inside && t == Tab::LightField) {
      if (auto hit = lf::locate_mi(g, x, y)) {
        std::snprintf(buf, sizeof buf, "   MI (%d, %d) pixel (%d, %d)", hit->row, hit->col, hit->r,
                      hit->c);
        s += buf;
      } else {
        s += "   between micro images";
      }
      const lf::Image& im = e->lf->image;
      const double scale = im.max_value();
      s += im.bits() == 16 ? "   RGB16" : "   RGB";
      for (int c = 0; c < std::min(3, im.channels()); ++c)
        s += " " + std::to_string(int(im.get(x, y, c) * scale + 0.5));
    } else if (inside) {
      const TabResult& r = results_[int(t)];
      const int cell = int(p.placement.scale.x);
      if (auto hit = lf::locate_cell(g, cell, x, y)) {
        std::snprintf(buf, sizeof buf, "   MI (%d, %d)", hit->row, hit->col);
        s += buf;
      }
      if (r.shown && r.shown->depth && !r.depth.k.empty()) {
        s += "   K " + std::to_string(r.depth.k[size_t(y) * p.width + x]);
      } else if (!r.pixels.rgba.empty() && x < r.pixels.width && y < r.pixels.height) {
        s += "   RGB";  // as shown: the rendering quantised to 8 bits
        for (int c = 0; c < 3; ++c)
          s += " " + std::to_string(int(r.pixels.rgba[(size_t(y) * r.pixels.width + x) * 4 + c]));
      } else if (!r.image.empty()) {
        s += "   RGB";
        for (int c = 0; c < 3; ++c)
          s += " " + std::to_string(
                         int(r.image.at(x, y, std::min(c, r.image.channels - 1)) * 255 + 0.5f));
      }
    }
  }
  if (!options_.deterministic && timing_.valid) {
    std::snprintf(buf, sizeof buf, "   %s: render %.0f ms, change to frame %.0f ms",
                  tab_label(timing_.tab), timing_.render_ms, timing_.change_to_frame_ms);
    s += buf;
  }
  return s;
}

}  // namespace lfapp
