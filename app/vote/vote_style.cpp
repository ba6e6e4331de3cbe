#include "vote/vote_style.hpp"

#include <imgui.h>
#include <imgui_impl_opengl3.h>

#include <algorithm>
#include <string>

#include "lfview/util/font_file.hpp"

namespace lfapp::vote {
namespace {

ImFont* add_font(float size) {
  ImGuiIO& io = ImGui::GetIO();
  if (const std::string path = lf::dejavu_sans_path(); !path.empty())
    return io.Fonts->AddFontFromFileTTF(path.c_str(), size);
  ImFontConfig config;
  config.SizePixels = size;
  return io.Fonts->AddFontDefault(&config);
}

}  // namespace

KioskFonts load_kiosk_fonts(int screen_height) {
  const float s = std::clamp(screen_height / 1080.f, 0.5f, 2.f);
  ImGuiIO& io = ImGui::GetIO();
  const bool had_texture = io.Fonts->TexID != nullptr;
  io.Fonts->Clear();
  KioskFonts f;
  f.body = add_font(30 * s);  // the first font is ImGui's default
  f.small = add_font(20 * s);
  f.large = add_font(52 * s);
  if (had_texture) {
    ImGui_ImplOpenGL3_DestroyFontsTexture();
    ImGui_ImplOpenGL3_CreateFontsTexture();
  }
  return f;
}

void apply_kiosk_style(float scale) {
  ImGuiStyle& st = ImGui::GetStyle();
  st.WindowPadding = ImVec2(0, 0);
  st.WindowBorderSize = 0;
  st.FrameRounding = 6 * scale;
  st.FramePadding = ImVec2(12 * scale, 8 * scale);
  st.ItemSpacing = ImVec2(12 * scale, 10 * scale);
  ImVec4* c = st.Colors;
  c[ImGuiCol_Text] = ImVec4(0.04f, 0.04f, 0.04f, 1);
  c[ImGuiCol_WindowBg] = ImVec4(0, 0, 0, 0);
  c[ImGuiCol_Button] = ImVec4(0.62f, 0.62f, 0.62f, 1);
  c[ImGuiCol_ButtonHovered] = ImVec4(0.70f, 0.70f, 0.70f, 1);
  c[ImGuiCol_ButtonActive] = ImVec4(0.78f, 0.78f, 0.78f, 1);
  c[ImGuiCol_Border] = ImVec4(0.2f, 0.2f, 0.2f, 1);
}

}  // namespace lfapp::vote
