// OSMesa through dlopen. This TU includes GL/osmesa.h (and so GL/gl.h) for
// its constants and types only, and never gl_api.hpp: the two clash.
#include "gl/osmesa_context.hpp"

#include <GL/osmesa.h>
#include <dlfcn.h>

#include <stdexcept>
#include <string>

#include "gl/platform_error.hpp"

namespace lfgl {

namespace {

using CreateAttribsFn = OSMesaContext (*)(const int*, OSMesaContext);
using MakeCurrentFn = GLboolean (*)(OSMesaContext, void*, GLenum, GLsizei, GLsizei);
using DestroyFn = void (*)(OSMesaContext);

template <class Fn>
Fn symbol(void* library, const char* name) {
  void* p = dlsym(library, name);
  if (!p) throw PlatformError(std::string("libOSMesa.so.8 lacks ") + name);
  return reinterpret_cast<Fn>(p);
}

}  // namespace

OsMesaContext::OsMesaContext(int width, int height) : width_(width), height_(height) {
  if (width < 1 || height < 1 || width > 16384 || height > 16384)
    throw std::runtime_error("headless framebuffer size " + std::to_string(width) + "x" +
                             std::to_string(height) + " is outside 1..16384");
  buffer_.resize(size_t(width) * height * 4);
  library_ = dlopen("libOSMesa.so.8", RTLD_NOW | RTLD_LOCAL);
  if (!library_)
    throw PlatformError(std::string("cannot load libOSMesa.so.8 (install libosmesa6): ") +
                        dlerror());
  try {
    auto create = symbol<CreateAttribsFn>(library_, "OSMesaCreateContextAttribs");
    auto make_current = symbol<MakeCurrentFn>(library_, "OSMesaMakeCurrent");
    get_proc_ = symbol<GetProcAddressFn>(library_, "OSMesaGetProcAddress");
    const int attribs[] = {OSMESA_FORMAT,
                           OSMESA_RGBA,
                           OSMESA_DEPTH_BITS,
                           0,
                           OSMESA_STENCIL_BITS,
                           0,
                           OSMESA_PROFILE,
                           OSMESA_CORE_PROFILE,
                           OSMESA_CONTEXT_MAJOR_VERSION,
                           3,
                           OSMESA_CONTEXT_MINOR_VERSION,
                           3,
                           0};
    context_ = create(attribs, nullptr);
    if (!context_) throw PlatformError("OSMesaCreateContextAttribs failed (OpenGL 3.3 core)");
    if (!make_current(static_cast<OSMesaContext>(context_), buffer_.data(), GL_UNSIGNED_BYTE, width,
                      height))
      throw PlatformError("OSMesaMakeCurrent failed");
  } catch (...) {
    if (context_)
      symbol<DestroyFn>(library_, "OSMesaDestroyContext")(static_cast<OSMesaContext>(context_));
    dlclose(library_);
    throw;
  }
}

OsMesaContext::~OsMesaContext() {
  symbol<DestroyFn>(library_, "OSMesaDestroyContext")(static_cast<OSMesaContext>(context_));
  // The library stays loaded: llvmpipe keeps threads and atexit handlers.
}

}  // namespace lfgl
