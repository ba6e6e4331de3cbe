#pragma once
// Checks of the paths a command is given, made before it does any work, so
// that a directory given as a file (or a file as a folder, or an output in a
// folder that does not exist) is one clear InputError, not a library's
// message after minutes of rendering. `what` names the argument ("FILE",
// "-o", "--votes").
#include <string>

namespace lf {

// An existing file that is not a directory (devices and FIFOs are left to the
// reader: /dev/null is a fine empty script).
void require_input_file(const std::string& what, const std::string& path);

// A path a file can be written to: not a directory, and its folder exists.
void require_output_file(const std::string& what, const std::string& path);

// A folder to write into: an existing folder or a new one, not a file.
void require_output_folder(const std::string& what, const std::string& path);

}  // namespace lf
