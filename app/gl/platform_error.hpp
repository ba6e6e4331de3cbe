#pragma once
// The platform lfview draws on is unavailable: no display, no OSMesa or EGL
// library, no OpenGL 3.3 context. One type for every command, so that each
// reports it the same way: one line on stderr and exit status 3 (README,
// "Exit status").
#include <stdexcept>

namespace lfgl {

class PlatformError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace lfgl
