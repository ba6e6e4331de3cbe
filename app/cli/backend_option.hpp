#pragma once
// --backend auto|egl|osmesa: the headless GL back end of `shot` and
// `vote --script` (gl/headless_context.hpp), one option and one help text.
#include <CLI/CLI.hpp>

#include "gl/headless_context.hpp"

namespace lfapp {

// A bad name is lf::InputError (exit 2) naming the valid ones.
CLI::Option* add_backend_option(CLI::App* cmd, lfgl::HeadlessBackend& backend);

}  // namespace lfapp
