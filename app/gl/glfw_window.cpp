#include "gl/glfw_window.hpp"

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>

#include <cstdlib>
#include <stdexcept>
#include <string>

#include "gl/platform_error.hpp"

namespace lfgl {
namespace {

std::string g_last_error;

void on_error(int, const char* description) {
  g_last_error = description;
}

void on_drop_files(GLFWwindow* w, int count, const char** paths) {
  auto* self = static_cast<GlfwWindow*>(glfwGetWindowUserPointer(w));
  if (!self || !self->on_drop) return;
  self->on_drop(std::vector<std::string>(paths, paths + count));
}

}  // namespace

bool GlfwWindow::display_available() {
  const char* x = std::getenv("DISPLAY");
  const char* wl = std::getenv("WAYLAND_DISPLAY");
  return (x && *x) || (wl && *wl);
}

GetProcAddressFn GlfwWindow::get_proc() {
  return reinterpret_cast<GetProcAddressFn>(&glfwGetProcAddress);
}

void GlfwWindow::wake() {
  glfwPostEmptyEvent();
}

GlfwWindow::GlfwWindow(const Options& o) {
  glfwSetErrorCallback(on_error);
  if (!glfwInit()) throw PlatformError("cannot open a window: " + g_last_error);
  glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 3);
  glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 3);
  glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
  glfwWindowHint(GLFW_OPENGL_FORWARD_COMPAT, GLFW_TRUE);
  window_ = glfwCreateWindow(o.width, o.height, o.title.c_str(), nullptr, nullptr);
  if (!window_) {
    glfwTerminate();
    throw PlatformError("cannot create an OpenGL 3.3 window: " + g_last_error);
  }
  glfwSetWindowUserPointer(window_, this);
  glfwSetDropCallback(window_, on_drop_files);
  glfwMakeContextCurrent(window_);
  glfwSwapInterval(1);
  if (o.fullscreen) set_fullscreen(true);
}

GlfwWindow::~GlfwWindow() {
  glfwDestroyWindow(window_);
  glfwTerminate();
}

bool GlfwWindow::should_close() const {
  return glfwWindowShouldClose(window_);
}
void GlfwWindow::request_close() {
  glfwSetWindowShouldClose(window_, GLFW_TRUE);
}
void GlfwWindow::swap_buffers() {
  glfwSwapBuffers(window_);
}
void GlfwWindow::poll_events() {
  glfwPollEvents();
}

void GlfwWindow::wait_events(double timeout_s) {
  if (timeout_s < 0)
    glfwWaitEvents();
  else
    glfwWaitEventsTimeout(timeout_s);
}

void GlfwWindow::framebuffer_size(int& width, int& height) const {
  glfwGetFramebufferSize(window_, &width, &height);
}

void GlfwWindow::set_fullscreen(bool on) {
  if (on == fullscreen_) return;
  if (on) {
    GLFWmonitor* monitor = glfwGetPrimaryMonitor();
    const GLFWvidmode* mode = monitor ? glfwGetVideoMode(monitor) : nullptr;
    if (!mode) return;  // no monitor to fill: stay windowed
    glfwGetWindowPos(window_, &windowed_x_, &windowed_y_);
    glfwGetWindowSize(window_, &windowed_w_, &windowed_h_);
    glfwSetWindowMonitor(window_, monitor, 0, 0, mode->width, mode->height, mode->refreshRate);
  } else {
    glfwSetWindowMonitor(window_, nullptr, windowed_x_, windowed_y_, windowed_w_, windowed_h_,
                         GLFW_DONT_CARE);
  }
  fullscreen_ = on;
}

}  // namespace lfgl
