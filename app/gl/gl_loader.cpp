// Loads the GL functions the ImGui OpenGL3 backend calls (through the
// imgl3wProcs table its loader header declares) and the few the app adds.
//
// We define imgl3wProcs ourselves and fill it member by member instead of
// compiling the header's own implementation (IMGL3W_IMPL): Debian's imgui 1.86
// header lists 54 function names but declares `GL3WglProc ptr[53]`, so its
// load_procs() writes ptr[53], past the array (UBSan/ASan abort every GL test).
// Its imgl3wInit() would also open libGL through GLX, which fails under OSMesa.
#include <stdexcept>
#include <string>

#include "gl/gl_api.hpp"
#include "gl/platform_error.hpp"

// The one definition of the table the backend's gl* macros read.
union GL3WProcs imgl3wProcs;

namespace lfgl {

Extra extra;

namespace {

template <class Fn>
void load_one(Fn& fn, GetProcAddressFn get_proc, const char* name) {
  fn = reinterpret_cast<Fn>(get_proc(name));
  if (!fn) throw PlatformError(std::string("OpenGL function ") + name + " is missing");
}

// A table: clang-format 14 does not reach a fixed point on it.
// clang-format off
// Every member of GL3WProcs::gl, in the header's order.
#define LFGL_IMGUI_FUNCTIONS(X) \
  X(ActiveTexture) X(AttachShader) X(BindBuffer) X(BindSampler) X(BindTexture) \
  X(BindVertexArray) X(BlendEquation) X(BlendEquationSeparate) X(BlendFuncSeparate) \
  X(BufferData) X(BufferSubData) X(Clear) X(ClearColor) X(CompileShader) X(CreateProgram) \
  X(CreateShader) X(DeleteBuffers) X(DeleteProgram) X(DeleteShader) X(DeleteTextures) \
  X(DeleteVertexArrays) X(DetachShader) X(Disable) X(DrawElements) X(DrawElementsBaseVertex) \
  X(Enable) X(EnableVertexAttribArray) X(GenBuffers) X(GenTextures) X(GenVertexArrays) \
  X(GetAttribLocation) X(GetError) X(GetIntegerv) X(GetProgramInfoLog) X(GetProgramiv) \
  X(GetShaderInfoLog) X(GetShaderiv) X(GetString) X(GetStringi) X(GetUniformLocation) \
  X(IsEnabled) X(LinkProgram) X(PixelStorei) X(PolygonMode) X(ReadPixels) X(Scissor) \
  X(ShaderSource) X(TexImage2D) X(TexParameteri) X(Uniform1i) X(UniformMatrix4fv) X(UseProgram) \
  X(VertexAttribPointer) X(Viewport)
// Every member of lfgl::Extra (gl_api.hpp), in its order.
#define LFGL_EXTRA_FUNCTIONS(X) \
  X(TexSubImage2D) X(Finish) X(GenFramebuffers) X(DeleteFramebuffers) \
  X(BindFramebuffer) X(GenRenderbuffers) X(DeleteRenderbuffers) X(BindRenderbuffer) \
  X(RenderbufferStorage) X(FramebufferRenderbuffer) X(CheckFramebufferStatus)
// clang-format on

#define LFGL_COUNT(name) +1
constexpr int kImguiFunctions = 0 LFGL_IMGUI_FUNCTIONS(LFGL_COUNT);
#undef LFGL_COUNT
// A header with another set of functions must be looked at, not half loaded.
static_assert(sizeof(imgl3wProcs.gl) == kImguiFunctions * sizeof(GL3WglProc),
              "the ImGui loader header's function table changed: update LFGL_IMGUI_FUNCTIONS");
#define LFGL_COUNT(name) +1
constexpr int kExtraFunctions = 0 LFGL_EXTRA_FUNCTIONS(LFGL_COUNT);
#undef LFGL_COUNT
// A member added to Extra and not to the table would stay null.
static_assert(sizeof(Extra) == kExtraFunctions * sizeof(void (*)()),
              "lfgl::Extra and LFGL_EXTRA_FUNCTIONS differ");

}  // namespace

void load_gl(GetProcAddressFn get_proc) {
#define LFGL_LOAD(name) load_one(imgl3wProcs.gl.name, get_proc, "gl" #name);
  LFGL_IMGUI_FUNCTIONS(LFGL_LOAD)
#undef LFGL_LOAD
  GLint major = 0;
  imgl3wProcs.gl.GetIntegerv(GL_MAJOR_VERSION, &major);
  if (major < 3) throw PlatformError("OpenGL 3.3 is not available in this context");
#define LFGL_LOAD_EXTRA(name) load_one(extra.name, get_proc, "gl" #name);
  LFGL_EXTRA_FUNCTIONS(LFGL_LOAD_EXTRA)
#undef LFGL_LOAD_EXTRA
}

}  // namespace lfgl
