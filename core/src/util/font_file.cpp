#include "lfview/util/font_file.hpp"

#include <filesystem>
#include <system_error>

namespace lf {

std::string dejavu_sans_path() {
  std::error_code ec;
  return std::filesystem::is_regular_file(kDejaVuSansPath, ec) ? kDejaVuSansPath : "";
}

}  // namespace lf
