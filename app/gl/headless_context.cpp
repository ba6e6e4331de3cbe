#include "gl/headless_context.hpp"

#include <stdexcept>

#include "gl/egl_context.hpp"
#include "gl/osmesa_context.hpp"
#include "gl/platform_error.hpp"
#include "lfview/util/error.hpp"

namespace lfgl {

namespace {

struct NamedBackend {
  const char* name;
  HeadlessBackend backend;
};
constexpr NamedBackend kBackends[] = {{"auto", HeadlessBackend::Auto},
                                      {"egl", HeadlessBackend::Egl},
                                      {"osmesa", HeadlessBackend::OsMesa}};

}  // namespace

const char* backend_name(HeadlessBackend backend) {
  for (const NamedBackend& b : kBackends)
    if (b.backend == backend) return b.name;
  return "?";
}

HeadlessBackend parse_backend(const std::string& name) {
  for (const NamedBackend& b : kBackends)
    if (name == b.name) return b.backend;
  throw lf::InputError("--backend '" + name + "': expected " + kHeadlessBackendNames);
}

std::unique_ptr<HeadlessContext> make_headless_context(HeadlessBackend backend, int width,
                                                       int height) {
  if (width < 1 || height < 1 || width > 16384 || height > 16384)
    throw std::runtime_error("headless framebuffer size " + std::to_string(width) + "x" +
                             std::to_string(height) + " is outside 1..16384");
  // A back end asked for by name: what is missing, and the other names.
  auto named = [&](auto make) -> std::unique_ptr<HeadlessContext> {
    try {
      return make();
    } catch (const PlatformError& e) {
      throw PlatformError(std::string("--backend ") + backend_name(backend) + ": " + e.what() +
                          " (valid: " + kHeadlessBackendNames + ")");
    }
  };
  switch (backend) {
    case HeadlessBackend::Egl:
      return named([&] { return std::make_unique<EglContext>(width, height); });
    case HeadlessBackend::OsMesa:
      return named([&] { return std::make_unique<OsMesaContext>(width, height); });
    case HeadlessBackend::Auto:
      break;
  }
  try {
    return std::make_unique<EglContext>(width, height);
  } catch (const PlatformError& egl) {
    try {
      return std::make_unique<OsMesaContext>(width, height);
    } catch (const PlatformError& osmesa) {
      throw PlatformError(std::string("no headless OpenGL 3.3 (--backend auto, valid ") +
                          kHeadlessBackendNames + "): egl: " + egl.what() +
                          "; osmesa: " + osmesa.what());
    }
  }
}

}  // namespace lfgl
