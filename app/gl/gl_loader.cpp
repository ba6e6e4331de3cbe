// The one translation unit that defines the ImGui GL loader (IMGL3W_IMPL):
// its imgl3wInit() would open libGL through GLX, which fails under OSMesa, so
// we only ever call imgl3wInit2() with the context's own get-proc function.
#define IMGL3W_IMPL
#include <stdexcept>
#include "gl/platform_error.hpp"
#include <string>

#include "gl/gl_api.hpp"

namespace lfgl {

Extra extra;

namespace {

template <class Fn>
void load_one(Fn& fn, GetProcAddressFn get_proc, const char* name) {
  fn = reinterpret_cast<Fn>(get_proc(name));
  if (!fn) throw PlatformError(std::string("OpenGL function ") + name + " is missing");
}

}  // namespace

void load_gl(GetProcAddressFn get_proc) {
  if (imgl3wInit2(reinterpret_cast<GL3WGetProcAddressProc>(get_proc)) != GL3W_OK)
    throw PlatformError("OpenGL 3.3 is not available in this context");
  for (GL3WglProc p : imgl3wProcs.ptr)
    if (!p) throw PlatformError("the OpenGL context lacks a function the ImGui backend needs");
  load_one(extra.TexSubImage2D, get_proc, "glTexSubImage2D");
  load_one(extra.GenerateMipmap, get_proc, "glGenerateMipmap");
  load_one(extra.Finish, get_proc, "glFinish");
}

}  // namespace lfgl
