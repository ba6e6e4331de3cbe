#include "gl/dynamic_library.hpp"

#include <dlfcn.h>

#include <cstdlib>

namespace lfgl {

DynamicLibrary::DynamicLibrary(const char* name, const char* env_override, const char* package) {
  const char* chosen = std::getenv(env_override);
  name_ = chosen && *chosen ? chosen : name;
  handle_ = dlopen(name_.c_str(), RTLD_NOW | RTLD_LOCAL);
  if (!handle_) {
    const char* why = dlerror();
    throw PlatformError("cannot load " + name_ + " (install " + package +
                        "): " + (why ? why : "unknown dlopen error"));
  }
}

void* DynamicLibrary::address(const char* symbol) const {
  void* p = dlsym(handle_, symbol);
  if (!p) throw PlatformError(name_ + " lacks " + symbol);
  return p;
}

}  // namespace lfgl
