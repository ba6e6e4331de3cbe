// EGL through dlopen. This TU includes EGL/egl.h for its types and constants
// only, and never gl_api.hpp.
#include "gl/egl_context.hpp"

#include <EGL/egl.h>
#include <EGL/eglext.h>

#include <cstdio>
#include <cstring>
#include <string>

namespace lfgl {

namespace {

// The EGL entry points used, resolved once from the library.
struct Egl {
  PFNEGLGETPROCADDRESSPROC GetProcAddress;
  PFNEGLQUERYSTRINGPROC QueryString;
  PFNEGLGETERRORPROC GetError;
  PFNEGLINITIALIZEPROC Initialize;
  PFNEGLTERMINATEPROC Terminate;
  PFNEGLBINDAPIPROC BindAPI;
  PFNEGLCHOOSECONFIGPROC ChooseConfig;
  PFNEGLCREATECONTEXTPROC CreateContext;
  PFNEGLDESTROYCONTEXTPROC DestroyContext;
  PFNEGLMAKECURRENTPROC MakeCurrent;

  explicit Egl(const DynamicLibrary& l)
      : GetProcAddress(l.function<PFNEGLGETPROCADDRESSPROC>("eglGetProcAddress")),
        QueryString(l.function<PFNEGLQUERYSTRINGPROC>("eglQueryString")),
        GetError(l.function<PFNEGLGETERRORPROC>("eglGetError")),
        Initialize(l.function<PFNEGLINITIALIZEPROC>("eglInitialize")),
        Terminate(l.function<PFNEGLTERMINATEPROC>("eglTerminate")),
        BindAPI(l.function<PFNEGLBINDAPIPROC>("eglBindAPI")),
        ChooseConfig(l.function<PFNEGLCHOOSECONFIGPROC>("eglChooseConfig")),
        CreateContext(l.function<PFNEGLCREATECONTEXTPROC>("eglCreateContext")),
        DestroyContext(l.function<PFNEGLDESTROYCONTEXTPROC>("eglDestroyContext")),
        MakeCurrent(l.function<PFNEGLMAKECURRENTPROC>("eglMakeCurrent")) {}

  // "eglInitialize failed (EGL error 0x3001)".
  PlatformError failure(const std::string& what) const {
    char code[16];
    std::snprintf(code, sizeof code, "0x%04x", unsigned(GetError()));
    return PlatformError(what + " failed (EGL error " + code + ")");
  }
};

// Whether the space-separated `list` names `extension` exactly.
bool has_extension(const char* list, const char* extension) {
  const size_t n = std::strlen(extension);
  for (const char* p = list; p && (p = std::strstr(p, extension)); p += n)
    if ((p == list || p[-1] == ' ') && (p[n] == ' ' || p[n] == '\0')) return true;
  return false;
}

}  // namespace

EglContext::EglContext(int width, int height)
    : width_(width), height_(height), library_("libEGL.so.1", "LFVIEW_EGL_LIBRARY", "libegl1") {
  const Egl egl(library_);
  // Without a vendor library (libegl-mesa0) libglvnd lists no platforms.
  const char* client = egl.QueryString(EGL_NO_DISPLAY, EGL_EXTENSIONS);
  if (!has_extension(client, "EGL_MESA_platform_surfaceless"))
    throw PlatformError(
        "EGL has no surfaceless platform (EGL_MESA_platform_surfaceless; install libegl-mesa0)");
  auto get_display = reinterpret_cast<PFNEGLGETPLATFORMDISPLAYEXTPROC>(
      egl.GetProcAddress("eglGetPlatformDisplayEXT"));
  if (!get_display) throw PlatformError("EGL lacks eglGetPlatformDisplayEXT");
  display_ = get_display(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr);
  if (display_ == EGL_NO_DISPLAY) throw egl.failure("eglGetPlatformDisplayEXT (surfaceless)");
  EGLint major = 0, minor = 0;
  if (!egl.Initialize(display_, &major, &minor)) {
    display_ = nullptr;
    throw egl.failure("eglInitialize (surfaceless)");
  }
  try {
    const char* extensions = egl.QueryString(display_, EGL_EXTENSIONS);
    if (!has_extension(extensions, "EGL_KHR_surfaceless_context"))
      throw PlatformError("EGL lacks EGL_KHR_surfaceless_context");
    if (!egl.BindAPI(EGL_OPENGL_API)) throw egl.failure("eglBindAPI (OpenGL)");
    const EGLint config_attribs[] = {EGL_SURFACE_TYPE, EGL_PBUFFER_BIT, EGL_RENDERABLE_TYPE,
                                     EGL_OPENGL_BIT, EGL_NONE};
    EGLConfig config = nullptr;
    EGLint configs = 0;
    if (!egl.ChooseConfig(display_, config_attribs, &config, 1, &configs) || configs < 1)
      throw PlatformError("EGL has no OpenGL configuration on the surfaceless platform");
    const EGLint context_attribs[] = {EGL_CONTEXT_MAJOR_VERSION,
                                      3,
                                      EGL_CONTEXT_MINOR_VERSION,
                                      3,
                                      EGL_CONTEXT_OPENGL_PROFILE_MASK,
                                      EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT,
                                      EGL_NONE};
    context_ = egl.CreateContext(display_, config, EGL_NO_CONTEXT, context_attribs);
    if (context_ == EGL_NO_CONTEXT) throw egl.failure("eglCreateContext (OpenGL 3.3 core)");
    if (!egl.MakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, context_))
      throw egl.failure("eglMakeCurrent (no surface)");
    // EGL 1.5 and Mesa give core GL functions too (EGL_KHR_get_all_proc_addresses).
    get_proc_ = reinterpret_cast<GetProcAddressFn>(egl.GetProcAddress);
    keep_loaded("_dri.so");  // the driver Mesa chose (docs/sanitizers.md)
  } catch (...) {
    release();
    throw;
  }
}

EglContext::~EglContext() {
  release();
}

void EglContext::release() {
  const Egl egl(library_);
  if (context_) {
    egl.MakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
    egl.DestroyContext(display_, context_);
  }
  if (display_) egl.Terminate(display_);
  context_ = display_ = nullptr;
}

}  // namespace lfgl
