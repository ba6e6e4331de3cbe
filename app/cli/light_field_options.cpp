#include "cli/light_field_options.hpp"

#include <cmath>
#include <cstdlib>

#include "cli/number_options.hpp"
#include "lfview/image/image_io.hpp"
#include "lfview/synth/demo.hpp"
#include "lfview/util/error.hpp"
#include "lfview/util/paths.hpp"

namespace lfapp {

void add_light_field_options(CLI::App* cmd, LightFieldOptions& o, bool with_view) {
  cmd->add_option("FILE", o.file,
                  "Lenslet image (PNG 8/16-bit, JPEG, BMP, TGA), or 'demo' for the embedded one.")
      ->required();
  cmd->add_option(
      "--mi", o.mi,
      "Micro-image pitch in pixels, P or PxQ (x by y), fractional allowed (74.5x74.47). "
      "Required for files; the demo's is 37.");
  cmd->add_option("--offset", o.offset,
                  "Grid origin X,Y in pixels: top-left of MI (0,0), >= 0. Default 0,0.")
      ->delimiter(',')
      ->expected(2);
  integer_in(cmd->add_option("--max-pixels", o.max_pixels,
                             "Refuse images with more pixels than this. Default 2^28."),
             1, 1000000000000)
      ->capture_default_str();
  if (!with_view) return;
  integer_in(cmd->add_option(
                 "--pov", o.pov,
                 "Point of view R,C: offsets from the MI centre (0,0 is the middle). Default 0,0."),
             -kMaxPixelSize, kMaxPixelSize)
      ->delimiter(',')
      ->expected(2);
  cmd->add_flag("--flip", o.flip,
                "Rotate every patch by 180 degrees (Keplerian cameras). Default off.");
}

void parse_pitch(const std::string& text, double& px, double& py) {
  auto bad = [&] {
    return lf::InputError("--mi '" + text + "': expected a pitch P or PxQ in pixels, each 1.." +
                          std::to_string(kMaxPixelSize) + " (e.g. 74 or 74.5x74.47)");
  };
  const size_t x = text.find_first_of("xX");
  auto number = [&](const std::string& s) {
    char* end = nullptr;
    double v = std::strtod(s.c_str(), &end);
    if (s.empty() || *end != '\0' || !(v >= 1 && v <= kMaxPixelSize)) throw bad();
    return v;
  };
  if (x == std::string::npos) {
    px = py = number(text);
  } else {
    px = number(text.substr(0, x));
    py = number(text.substr(x + 1));
  }
}

lf::LightField open_light_field(const LightFieldOptions& o) {
  lf::LightField lf;
  lf::GridSpec spec;
  double pitch_x = 0, pitch_y = 0;
  if (!o.mi.empty()) parse_pitch(o.mi, pitch_x, pitch_y);  // before a long decode
  if (o.file == "demo") {
    lf = lf::make_demo_light_field();
    spec = lf.grid.spec();
  } else {
    lf::require_input_file("FILE", o.file);
    if (o.mi.empty())
      throw lf::InputError("--mi is required for '" + o.file +
                           "': the micro-image pitch in pixels (P or PxQ)");
    lf.image = lf::load_image(o.file, lf::LoadOptions{o.max_pixels});
  }
  if (!o.mi.empty()) spec.pitch_x = pitch_x, spec.pitch_y = pitch_y;
  if (o.offset.size() == 2) {
    spec.origin_x = o.offset[0];
    spec.origin_y = o.offset[1];
  }
  lf.grid = lf::LensletGrid(lf.image.width(), lf.image.height(), spec);
  return lf;
}

lf::ViewParams view_params(const LightFieldOptions& o) {
  lf::ViewParams v;
  if (o.pov.size() == 2) {
    v.pov_row = o.pov[0];
    v.pov_col = o.pov[1];
  }
  v.flip = o.flip;
  return v;
}

}  // namespace lfapp
