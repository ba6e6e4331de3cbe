#pragma once
// What `lfview analyze` needs from a session file (docs/session-format.md of
// the voting mode): each image's path, content, algorithm and parameters,
// the tests and their pairs, and the training pairs.
#include <string>

#include "lfview/analysis/design.hpp"

namespace lfapp {

// Throws lf::InputError naming the file and the place of a problem.
lf::analysis::SessionMap read_session_map(const std::string& path);

}  // namespace lfapp
