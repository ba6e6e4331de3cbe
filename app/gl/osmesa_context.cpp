// OSMesa through dlopen. This TU includes GL/osmesa.h (and so GL/gl.h) for
// its constants and types only, and never gl_api.hpp: the two clash.
#include "gl/osmesa_context.hpp"

#include <GL/osmesa.h>

namespace lfgl {

namespace {

using CreateAttribsFn = OSMesaContext (*)(const int*, OSMesaContext);
using MakeCurrentFn = GLboolean (*)(OSMesaContext, void*, GLenum, GLsizei, GLsizei);
using DestroyFn = void (*)(OSMesaContext);

}  // namespace

OsMesaContext::OsMesaContext(int width, int height)
    : width_(width),
      height_(height),
      buffer_(size_t(width) * height * 4),
      library_("libOSMesa.so.8", "LFVIEW_OSMESA_LIBRARY", "libosmesa6") {
  auto create = library_.function<CreateAttribsFn>("OSMesaCreateContextAttribs");
  auto make_current = library_.function<MakeCurrentFn>("OSMesaMakeCurrent");
  auto destroy = library_.function<DestroyFn>("OSMesaDestroyContext");
  get_proc_ = library_.function<GetProcAddressFn>("OSMesaGetProcAddress");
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
                    height)) {
    destroy(static_cast<OSMesaContext>(context_));
    throw PlatformError("OSMesaMakeCurrent failed");
  }
}

OsMesaContext::~OsMesaContext() {
  library_.function<DestroyFn>("OSMesaDestroyContext")(static_cast<OSMesaContext>(context_));
}

}  // namespace lfgl
