#include "gl/imgui_driver.hpp"

#define GLFW_INCLUDE_NONE  // GL comes from gl_api.hpp, never from GL/gl.h
#include <GLFW/glfw3.h>    // key codes only in headless mode
#include <imgui.h>
#include <imgui_impl_glfw.h>
#include <imgui_impl_opengl3.h>

#include <stdexcept>

#include "gl/gl_api.hpp"
#include "gl/glfw_window.hpp"
#include "gl/platform_error.hpp"

namespace lfgl {
namespace {

constexpr const char* kGlslVersion = "#version 330 core";

// FNV-1a over raw bytes.
void mix(uint64_t& h, const void* data, size_t n) {
  const auto* p = static_cast<const unsigned char*>(data);
  for (size_t i = 0; i < n; ++i) h = (h ^ p[i]) * 1099511628211ull;
}

uint64_t hash_draw_data(const ImDrawData* d) {
  uint64_t h = 1469598103934665603ull;
  if (!d) return h;
  for (int n = 0; n < d->CmdListsCount; ++n) {
    const ImDrawList* list = d->CmdLists[n];
    mix(h, list->VtxBuffer.Data, size_t(list->VtxBuffer.Size) * sizeof(ImDrawVert));
    mix(h, list->IdxBuffer.Data, size_t(list->IdxBuffer.Size) * sizeof(ImDrawIdx));
    for (const ImDrawCmd& c : list->CmdBuffer) {
      mix(h, &c.ClipRect, sizeof c.ClipRect);
      mix(h, &c.TextureId, sizeof c.TextureId);
      mix(h, &c.ElemCount, sizeof c.ElemCount);
    }
  }
  return h;
}

// The GLFW backend's key map, so headless keys mean what they mean in a window.
void map_keys(ImGuiIO& io) {
  const int map[][2] = {
      {ImGuiKey_Tab, GLFW_KEY_TAB},
      {ImGuiKey_LeftArrow, GLFW_KEY_LEFT},
      {ImGuiKey_RightArrow, GLFW_KEY_RIGHT},
      {ImGuiKey_UpArrow, GLFW_KEY_UP},
      {ImGuiKey_DownArrow, GLFW_KEY_DOWN},
      {ImGuiKey_PageUp, GLFW_KEY_PAGE_UP},
      {ImGuiKey_PageDown, GLFW_KEY_PAGE_DOWN},
      {ImGuiKey_Home, GLFW_KEY_HOME},
      {ImGuiKey_End, GLFW_KEY_END},
      {ImGuiKey_Insert, GLFW_KEY_INSERT},
      {ImGuiKey_Delete, GLFW_KEY_DELETE},
      {ImGuiKey_Backspace, GLFW_KEY_BACKSPACE},
      {ImGuiKey_Space, GLFW_KEY_SPACE},
      {ImGuiKey_Enter, GLFW_KEY_ENTER},
      {ImGuiKey_Escape, GLFW_KEY_ESCAPE},
      {ImGuiKey_KeyPadEnter, GLFW_KEY_KP_ENTER},
      {ImGuiKey_A, GLFW_KEY_A},
      {ImGuiKey_C, GLFW_KEY_C},
      {ImGuiKey_V, GLFW_KEY_V},
      {ImGuiKey_X, GLFW_KEY_X},
      {ImGuiKey_Y, GLFW_KEY_Y},
      {ImGuiKey_Z, GLFW_KEY_Z},
  };
  for (const auto& m : map) io.KeyMap[m[0]] = m[1];
}

}  // namespace

void apply_style() {
  ImGui::StyleColorsDark();
  ImGuiStyle& s = ImGui::GetStyle();
  s.WindowRounding = 0;
  s.ChildRounding = 0;
  s.FrameRounding = 2;
  s.TabRounding = 2;
  s.WindowBorderSize = 0;
  s.ItemSpacing = ImVec2(6, 4);
}

void ImGuiDriver::init_common() {
  IMGUI_CHECKVERSION();
  ImGui::CreateContext();
  ImGuiIO& io = ImGui::GetIO();
  io.IniFilename = nullptr;
  io.LogFilename = nullptr;
  apply_style();
}

ImGuiDriver::ImGuiDriver(GlfwWindow& window) : window_(&window) {
  init_common();
  if (!ImGui_ImplGlfw_InitForOpenGL(window.handle(), true) || !ImGui_ImplOpenGL3_Init(kGlslVersion))
    throw PlatformError("cannot initialise the ImGui OpenGL3 renderer");
}

ImGuiDriver::ImGuiDriver(int width, int height, float frame_time_s)
    : width_(width), height_(height), frame_time_(frame_time_s) {
  init_common();
  ImGuiIO& io = ImGui::GetIO();
  io.DisplaySize = ImVec2(float(width), float(height));
  io.DisplayFramebufferScale = ImVec2(1, 1);
  io.FontGlobalScale = 1;
  io.BackendPlatformName = "lfview_headless";
  map_keys(io);
  if (!ImGui_ImplOpenGL3_Init(kGlslVersion))
    throw PlatformError("cannot initialise the ImGui OpenGL3 renderer");
}

ImGuiDriver::~ImGuiDriver() {
  ImGui_ImplOpenGL3_Shutdown();
  if (window_) ImGui_ImplGlfw_Shutdown();
  ImGui::DestroyContext();
}

void ImGuiDriver::begin_frame(const HeadlessInput& in) {
  ImGui_ImplOpenGL3_NewFrame();
  if (window_) {
    ImGui_ImplGlfw_NewFrame();
  } else {
    ImGuiIO& io = ImGui::GetIO();
    io.DeltaTime = frame_time_;
    io.MousePos = ImVec2(in.mouse_x, in.mouse_y);
    for (int b = 0; b < 3; ++b) io.MouseDown[b] = in.mouse_down[b];
    io.MouseWheel = in.wheel;
    for (bool& k : io.KeysDown) k = false;
    for (int k : in.keys_down)
      if (k >= 0 && k < int(IM_ARRAYSIZE(io.KeysDown))) io.KeysDown[k] = true;
    io.KeyCtrl = in.ctrl;
    io.KeyShift = in.shift;
    io.KeyAlt = in.alt;
    if (!in.text.empty()) io.AddInputCharactersUTF8(in.text.c_str());
  }
  ImGui::NewFrame();
}

void ImGuiDriver::end_frame(float r, float g, float b) {
  ImGui::Render();
  ImDrawData* d = ImGui::GetDrawData();
  hash_ = hash_draw_data(d);
  glViewport(0, 0, int(d->DisplaySize.x * d->FramebufferScale.x),
             int(d->DisplaySize.y * d->FramebufferScale.y));
  glClearColor(r, g, b, 1);
  glClear(GL_COLOR_BUFFER_BIT);
  ImGui_ImplOpenGL3_RenderDrawData(d);
}

}  // namespace lfgl
