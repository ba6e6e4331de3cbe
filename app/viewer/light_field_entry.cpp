#include "viewer/light_field_entry.hpp"

#include <filesystem>

namespace lfapp {

std::string source_label(const lf::LightFieldSource& s) {
  if (s.path == "demo") {
    const lf::DemoSize d = s.demo_size;
    return "demo " + std::to_string(d.mi) + " px " + std::to_string(d.cols) + "x" +
           std::to_string(d.rows);
  }
  return std::filesystem::path(s.path).filename().string();
}

}  // namespace lfapp
