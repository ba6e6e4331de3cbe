#pragma once
// A GLFW window with an OpenGL 3.3 core context, current on the calling
// thread. The event loop is the caller's: wait_events() blocks until input
// arrives or another thread calls wake(), so an idle app uses no CPU.
#include <functional>
#include <string>
#include <vector>

#include "gl/get_proc.hpp"

struct GLFWwindow;

namespace lfgl {

class GlfwWindow {
 public:
  struct Options {
    int width = 1280, height = 800;
    std::string title = "lfview";
    bool fullscreen = false;
  };
  // Throws std::runtime_error when there is no display or no GL 3.3.
  explicit GlfwWindow(const Options& options);
  ~GlfwWindow();
  GlfwWindow(const GlfwWindow&) = delete;
  GlfwWindow& operator=(const GlfwWindow&) = delete;

  // True when an X11 or Wayland display is set in the environment.
  static bool display_available();
  // What load_gl() needs: glfwGetProcAddress.
  static GetProcAddressFn get_proc();
  // Wakes a wait_events() on the main thread; safe from any thread.
  static void wake();

  GLFWwindow* handle() const { return window_; }
  bool should_close() const;
  void request_close();
  void swap_buffers();
  // Blocks until an event (or wake()); timeout_s < 0 waits without limit.
  void wait_events(double timeout_s = -1);
  void poll_events();
  void framebuffer_size(int& width, int& height) const;

  // Switches between a window and full screen on the primary monitor.
  void set_fullscreen(bool on);
  bool fullscreen() const { return fullscreen_; }

  // Called with the paths of files dropped on the window.
  std::function<void(const std::vector<std::string>&)> on_drop;

 private:
  GLFWwindow* window_ = nullptr;
  bool fullscreen_ = false;
  int windowed_x_ = 0, windowed_y_ = 0, windowed_w_ = 0, windowed_h_ = 0;
};

}  // namespace lfgl
