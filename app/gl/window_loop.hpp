#pragma once
// The windowed event loop that keeps an idle app at zero CPU: it blocks in
// glfwWaitEvents until input arrives or another thread calls
// GlfwWindow::wake(), then draws a few frames (ImGui settles popups and
// auto-sized windows a frame late) and sleeps again.
#include <functional>

#include "gl/glfw_window.hpp"
#include "gl/imgui_driver.hpp"

namespace lfgl {

// What the UI wants after a frame.
struct FrameRequest {
  bool close = false;
  double wake_after_s = -1;  // >= 0: draw again after this long even without input (progress bars)
};

struct WindowLoopOptions {
  int frames_after_event = 3;
  float clear_rgb[3] = {0.1f, 0.1f, 0.11f};
  std::function<void()> after_present;  // after each swap: the frame is on its way to the screen
};

// Runs until the window is closed or ui() asks to close; returns the number of frames drawn.
long run_window_loop(GlfwWindow& window, ImGuiDriver& driver,
                     const std::function<FrameRequest()>& ui,
                     const WindowLoopOptions& options = {});

}  // namespace lfgl
