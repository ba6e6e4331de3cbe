#include "lfview/util/paths.hpp"

#include <filesystem>
#include <system_error>

#include "lfview/util/error.hpp"

namespace lf {
namespace fs = std::filesystem;
namespace {

// The folder a path lives in ("." for a bare name).
fs::path folder_of(const std::string& path) {
  const fs::path parent = fs::path(path).parent_path();
  return parent.empty() ? fs::path(".") : parent;
}

void require_parent_folder(const std::string& what, const std::string& path) {
  std::error_code ec;
  const fs::path folder = folder_of(path);
  if (!fs::is_directory(folder, ec))
    throw InputError(what + " '" + path + "': cannot write: the folder '" + folder.string() +
                     (fs::exists(folder, ec) ? "' is not a folder" : "' does not exist"));
}

}  // namespace

void require_input_file(const std::string& what, const std::string& path) {
  std::error_code ec;
  const fs::file_status st = fs::status(path, ec);
  if (!fs::exists(st)) throw InputError(what + " '" + path + "': cannot open: no such file");
  if (fs::is_directory(st))
    throw InputError(what + " '" + path + "': is a directory; expected a file");
}

void require_output_file(const std::string& what, const std::string& path) {
  std::error_code ec;
  if (path.empty()) throw InputError(what + ": an empty path; give a file name");
  if (fs::is_directory(path, ec))
    throw InputError(what + " '" + path + "': cannot write: it is a directory; give a file name");
  require_parent_folder(what, path);
}

void require_output_folder(const std::string& what, const std::string& path) {
  std::error_code ec;
  if (path.empty()) throw InputError(what + ": an empty path; give a folder");
  // A missing folder is made by the command (with its parents).
  if (fs::exists(path, ec) && !fs::is_directory(path, ec))
    throw InputError(what + " '" + path + "': cannot write: it is a file; expected a folder");
}

}  // namespace lf
