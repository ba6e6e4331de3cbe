#pragma once
// A headless OpenGL 3.3 core context, current on the calling thread, drawing
// into a width x height RGBA framebuffer that stays bound (read back with
// read_framebuffer). Two back ends, chosen by name as f3d and polyscope do:
//   egl     Mesa's EGL on its surfaceless platform (EGL_MESA_platform_surfaceless)
//           into a framebuffer object: what a GPU machine uses, and what stays
//           when Mesa drops OSMesa (25.1);
//   osmesa  Mesa's OSMesa into a client-memory buffer;
//   auto    egl, else osmesa.
// Both libraries are opened with dlopen (gl/dynamic_library.hpp): the binary
// runs where either is missing, and a missing one is a PlatformError.
#include <memory>
#include <string>

#include "gl/get_proc.hpp"

namespace lfgl {

enum class HeadlessBackend { Auto, Egl, OsMesa };

// "auto", "egl", "osmesa": the one table of names (CLI options, messages).
const char* backend_name(HeadlessBackend backend);
inline constexpr const char* kHeadlessBackendNames = "auto, egl or osmesa";
// Throws lf::InputError "--backend 'x': expected auto, egl or osmesa".
HeadlessBackend parse_backend(const std::string& name);

class HeadlessContext {
 public:
  virtual ~HeadlessContext() = default;
  virtual int width() const = 0;
  virtual int height() const = 0;
  // What load_gl() needs.
  virtual GetProcAddressFn get_proc() const = 0;
  // The back end it is: never Auto.
  virtual HeadlessBackend backend() const = 0;
};

// Creates the context of `backend` (Auto: EGL, then OSMesa). Throws
// std::runtime_error for a size outside 1..16384, PlatformError when the back
// end (for Auto: both) cannot give GL 3.3 core, naming why.
std::unique_ptr<HeadlessContext> make_headless_context(HeadlessBackend backend, int width,
                                                       int height);

}  // namespace lfgl
