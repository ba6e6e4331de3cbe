#pragma once
// The OSMesa back end of HeadlessContext: Mesa's software rasteriser
// (llvmpipe) drawing into a buffer in client memory, its default framebuffer.
// libOSMesa.so.8 is opened with dlopen at run time, never linked: linking it
// beside libGL would break the windowed path (shared/notes/headless-gl.md).
// GL/osmesa.h stays inside osmesa_context.cpp because its GL types clash with
// the ImGui loader header that the rest of the app uses.
#include <cstdint>
#include <vector>

#include "gl/dynamic_library.hpp"
#include "gl/headless_context.hpp"

namespace lfgl {

class OsMesaContext final : public HeadlessContext {
 public:
  // Throws PlatformError if OSMesa is missing or cannot give GL 3.3 core.
  OsMesaContext(int width, int height);
  ~OsMesaContext() override;
  OsMesaContext(const OsMesaContext&) = delete;
  OsMesaContext& operator=(const OsMesaContext&) = delete;

  int width() const override { return width_; }
  int height() const override { return height_; }
  GetProcAddressFn get_proc() const override { return get_proc_; }
  HeadlessBackend backend() const override { return HeadlessBackend::OsMesa; }

 private:
  int width_, height_;
  std::vector<uint8_t> buffer_;  // the default framebuffer, RGBA, bottom-up
  DynamicLibrary library_;
  void* context_ = nullptr;
  GetProcAddressFn get_proc_ = nullptr;
};

}  // namespace lfgl
