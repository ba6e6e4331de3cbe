#pragma once
// A system library opened with dlopen at run time, so that the binary starts
// where it is missing and only the command that needs it fails, with a
// PlatformError naming the library and the package that provides it. The
// environment variable given names another file to load instead (a Mesa
// built elsewhere; the tests point it at nothing to play "not installed").
#include <string>

#include "gl/platform_error.hpp"

namespace lfgl {

class DynamicLibrary {
 public:
  // Opens $env_override if set, else `name`; throws PlatformError
  // "cannot load NAME (install PACKAGE): dlerror".
  DynamicLibrary(const char* name, const char* env_override, const char* package);
  // Stays loaded: Mesa keeps threads and atexit handlers past its contexts.
  ~DynamicLibrary() = default;
  DynamicLibrary(const DynamicLibrary&) = delete;
  DynamicLibrary& operator=(const DynamicLibrary&) = delete;

  const std::string& name() const { return name_; }
  // The symbol as a function pointer; throws PlatformError "NAME lacks SYMBOL".
  template <class Fn>
  Fn function(const char* symbol) const {
    return reinterpret_cast<Fn>(address(symbol));
  }

 private:
  void* address(const char* symbol) const;
  std::string name_;
  void* handle_ = nullptr;
};

// Keeps every library loaded now whose file name ends with `suffix` mapped
// until the process ends (dlopen RTLD_NOLOAD | RTLD_NODELETE), even when its
// loader dlcloses it at exit. For Mesa's DRI drivers ("_dri.so"), which
// libEGL_mesa unloads at exit with memory their globals still hold: unmapped,
// LeakSanitizer sees that memory as leaked from "<unknown module>", and
// ThreadSanitizer's called_from_lib suppression needs the driver mapped.
void keep_loaded(const char* suffix);

}  // namespace lfgl
