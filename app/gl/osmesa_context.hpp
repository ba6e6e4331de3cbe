#pragma once
// A headless OpenGL 3.3 core context on Mesa's software rasteriser (llvmpipe).
// libOSMesa.so.8 is opened with dlopen at run time, never linked: linking it
// beside libGL would break the windowed path (shared/notes/headless-gl.md).
// GL/osmesa.h stays inside osmesa_context.cpp because its GL types clash with
// the ImGui loader header that the rest of the app uses.
#include <cstdint>
#include <vector>

#include "gl/get_proc.hpp"

namespace lfgl {

class OsMesaContext {
 public:
  // Creates the context on a width x height RGBA buffer and makes it current
  // on this thread. Throws std::runtime_error if OSMesa is missing or fails.
  OsMesaContext(int width, int height);
  ~OsMesaContext();
  OsMesaContext(const OsMesaContext&) = delete;
  OsMesaContext& operator=(const OsMesaContext&) = delete;

  int width() const { return width_; }
  int height() const { return height_; }
  // What load_gl() needs: OSMesaGetProcAddress.
  GetProcAddressFn get_proc() const { return get_proc_; }

 private:
  int width_, height_;
  std::vector<uint8_t> buffer_;  // the default framebuffer, RGBA, bottom-up
  void* library_ = nullptr;
  void* context_ = nullptr;
  GetProcAddressFn get_proc_ = nullptr;
};

}  // namespace lfgl
