#include "cli/backend_option.hpp"

#include <string>

namespace lfapp {

CLI::Option* add_backend_option(CLI::App* cmd, lfgl::HeadlessBackend& backend) {
  return cmd
      ->add_option_function<std::string>(
          "--backend", [&backend](const std::string& name) { backend = lfgl::parse_backend(name); },
          std::string("Headless OpenGL: ") + lfgl::kHeadlessBackendNames +
              ". egl is Mesa's EGL without a display (surfaceless), osmesa is Mesa's OSMesa; auto "
              "tries egl, then osmesa. Default auto.")
      ->type_name("auto|egl|osmesa");
}

}  // namespace lfapp
