#pragma once
// Owns the Dear ImGui context and its OpenGL3 renderer, in one of two modes:
// - window: input, size and time come from the GLFW backend;
// - headless: fixed display size, DPI scale 1 and frame time, input given per
//   frame as HeadlessInput. Same draw calls, so a headless frame is a faithful
//   picture of the window.
// Both modes write no imgui.ini (a leftover one changes layouts) and use the
// built-in font. Call load_gl() with the context's get-proc first.
#include <cstdint>
#include <string>
#include <vector>

namespace lfgl {

class GlfwWindow;

// What the user does during one headless frame. Keys are GLFW key codes,
// as in the window (ImGui 1.86 indexes io.KeysDown by the backend's codes).
struct HeadlessInput {
  float mouse_x = -1e6f, mouse_y = -1e6f;  // far outside = no mouse
  bool mouse_down[3] = {false, false, false};
  float wheel = 0;  // notches, + is away from the user
  std::vector<int> keys_down;
  bool ctrl = false, shift = false, alt = false;
  std::string text;  // characters typed
};

class ImGuiDriver {
 public:
  explicit ImGuiDriver(GlfwWindow& window);
  ImGuiDriver(int width, int height, float frame_time_s = 1.f / 60);
  ~ImGuiDriver();
  ImGuiDriver(const ImGuiDriver&) = delete;
  ImGuiDriver& operator=(const ImGuiDriver&) = delete;

  bool headless() const { return window_ == nullptr; }
  // Starts a frame (ImGui::NewFrame). `input` is used in headless mode only.
  void begin_frame(const HeadlessInput& input = {});
  // Ends it: clears to the colour and draws the UI into the bound framebuffer.
  void end_frame(float r = 0.1f, float g = 0.1f, float b = 0.11f);
  // Fingerprint of the last frame's draw data: two equal ones in a row mean
  // the layout has settled (auto-sized windows take a frame or two).
  uint64_t draw_hash() const { return hash_; }

 private:
  void init_common();
  GlfwWindow* window_ = nullptr;
  int width_ = 0, height_ = 0;
  float frame_time_ = 1.f / 60;
  uint64_t hash_ = 0;
};

// Applies lfview's UI style (dark, square, compact) to the current context.
void apply_style();

}  // namespace lfgl
