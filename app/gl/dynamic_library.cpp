#include "gl/dynamic_library.hpp"

#include <dlfcn.h>
#include <link.h>

#include <cstdlib>
#include <cstring>
#include <vector>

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

void keep_loaded(const char* suffix) {
  struct Search {
    const char* suffix;
    std::vector<std::string> names;
  } search{suffix, {}};
  dl_iterate_phdr(
      [](dl_phdr_info* info, size_t, void* data) {
        auto* s = static_cast<Search*>(data);
        const size_t n = std::strlen(info->dlpi_name), k = std::strlen(s->suffix);
        if (n >= k && std::strcmp(info->dlpi_name + n - k, s->suffix) == 0)
          s->names.emplace_back(info->dlpi_name);
        return 0;
      },
      &search);
  // Each dlopen adds a reference that is never dropped: the library stays.
  for (const std::string& name : search.names)
    dlopen(name.c_str(), RTLD_NOW | RTLD_NOLOAD | RTLD_NODELETE);
}

}  // namespace lfgl
