#include "viewer/light_field_entry.hpp"

#include <filesystem>

#include "cli/light_field_options.hpp"
#include "lfview/image/image_io.hpp"
#include "lfview/util/error.hpp"

namespace lfapp {

lf::LightField load_light_field(const LightFieldSource& s) {
  lf::LightField lf;
  lf::GridSpec spec;
  if (s.path == "demo") {
    lf = lf::make_demo_light_field(s.demo_size);
    spec = lf.grid.spec();
  } else {
    if (s.pitch.empty())
      throw lf::InputError("MI pitch is required for '" + s.path +
                           "': give it as P or PxQ pixels (--mi)");
    lf.image = lf::load_image(s.path, lf::LoadOptions{s.max_pixels});
  }
  if (!s.pitch.empty()) parse_pitch(s.pitch, spec.pitch_x, spec.pitch_y);
  if (s.origin_x != 0 || s.origin_y != 0) {
    spec.origin_x = s.origin_x;
    spec.origin_y = s.origin_y;
  }
  lf.grid = lf::LensletGrid(lf.image.width(), lf.image.height(), spec);
  return lf;
}

std::string source_label(const LightFieldSource& s) {
  if (s.path == "demo") {
    const lf::DemoSize d = s.demo_size;
    return "demo " + std::to_string(d.mi) + " px " + std::to_string(d.cols) + "x" +
           std::to_string(d.rows);
  }
  return std::filesystem::path(s.path).filename().string();
}

}  // namespace lfapp
