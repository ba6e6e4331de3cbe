#pragma once
// The EGL back end of HeadlessContext: Mesa's EGL on its surfaceless platform
// (EGL_MESA_platform_surfaceless: no display server, no window, no pbuffer),
// an OpenGL 3.3 core context made current with no surface
// (EGL_KHR_surfaceless_context): with no default framebuffer, the session
// draws into an OffscreenTarget. Mesa picks a GPU's render node when there is one and
// llvmpipe otherwise. libEGL.so.1 (libglvnd) is opened with dlopen at run time.
// EGL/egl.h stays inside egl_context.cpp, as GL/osmesa.h does in its file.
#include "gl/dynamic_library.hpp"
#include "gl/headless_context.hpp"

namespace lfgl {

class EglContext final : public HeadlessContext {
 public:
  // Throws PlatformError naming what is missing: the library, the platform
  // extension or a GL 3.3 core context.
  EglContext(int width, int height);
  ~EglContext() override;
  EglContext(const EglContext&) = delete;
  EglContext& operator=(const EglContext&) = delete;

  int width() const override { return width_; }
  int height() const override { return height_; }
  GetProcAddressFn get_proc() const override { return get_proc_; }
  HeadlessBackend backend() const override { return HeadlessBackend::Egl; }

 private:
  void release();
  int width_, height_;
  DynamicLibrary library_;
  void* display_ = nullptr;
  void* context_ = nullptr;
  GetProcAddressFn get_proc_ = nullptr;
};

}  // namespace lfgl
