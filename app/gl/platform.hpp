#pragma once
// lfview's GL platform layer: one binary that draws Dear ImGui either in a
// GLFW window or headless through EGL (surfaceless) or OSMesa, both loaded
// with dlopen at run time (gl/headless_context.hpp chooses by name).
//
// Window:
//   lfgl::GlfwWindow window({1280, 800, "lfview"});
//   lfgl::load_gl(lfgl::GlfwWindow::get_proc());
//   lfgl::ImGuiDriver driver(window);
//   lfgl::run_window_loop(window, driver, [&] { draw_ui(); return lfgl::FrameRequest{}; });
// Headless (deterministic: no ini, fixed size, DPI 1, fixed frame time):
//   lfgl::HeadlessSession s(lfgl::HeadlessBackend::Auto, 960, 600);
//   lf::Image shot = s.settle([&] { draw_ui(); }, input, [&] { return data_ready; });
//   lf::save_png("shot.png", shot);
// Textures: lfgl::GlTexture t; t.upload(image); ImGui::Image(t.id(), size);
// Screenshot tests compare with lf::compare_images (core/lfview/image_compare.hpp).
// Rules: call gl* only through gl/gl_api.hpp; keep GL/osmesa.h in
// osmesa_context.cpp and EGL/egl.h in egl_context.cpp; the window wakes from other threads with
// GlfwWindow::wake().
#include "gl/gl_api.hpp"
#include "gl/gl_texture.hpp"
#include "gl/glfw_window.hpp"
#include "gl/headless_session.hpp"
#include "gl/imgui_driver.hpp"
#include "gl/window_loop.hpp"
