// The one light-field opener (lfview/render/light_field_source.hpp).
#include "lfview/render/light_field_source.hpp"

#include <filesystem>

#include "lfview/image/image_io.hpp"
#include "lfview/util/error.hpp"
#include "lfview/util/paths.hpp"

namespace lf {

Camera source_camera(const LightFieldSource& s) {
  Camera c;
  bool have_pitch = false;
  if (s.path == "demo") {
    c.grid = {double(s.demo_size.mi), double(s.demo_size.mi), 0, 0};
    have_pitch = true;
  }
  std::string file = s.camera_file;
  std::error_code ec;
  if (file.empty() && s.path != "demo" &&
      std::filesystem::is_regular_file(camera_file_for(s.path), ec))
    file = camera_file_for(s.path);
  if (!file.empty()) {
    c = load_camera_file(file);
    have_pitch = true;
  }
  if (!s.pitch.empty()) {
    parse_pitch(s.pitch, c.grid.pitch_x, c.grid.pitch_y, "--mi");
    have_pitch = true;
  }
  if (!s.origin.empty()) parse_origin(s.origin, c.grid.origin_x, c.grid.origin_y, "--offset");
  if (s.flip) c.flip = *s.flip;
  if (!have_pitch)
    throw InputError("--mi is required for '" + s.path +
                     "': the micro-image pitch in pixels (P or PxQ), or a camera file " +
                     std::filesystem::path(camera_file_for(s.path)).filename().string() +
                     " beside it, or --camera FILE");
  return c;
}

LightField with_camera(LightField lf, const Camera& camera) {
  lf.grid = LensletGrid(lf.image.width(), lf.image.height(), camera.grid);
  lf.flip = camera.flip;
  return lf;
}

LightField open_light_field(const LightFieldSource& s) {
  const Camera camera = source_camera(s);  // bad camera values fail before decoding
  LightField lf;
  if (s.path == "demo")
    lf = make_demo_light_field(s.demo_size);
  else
    lf.image = (require_input_file("FILE", s.path), load_image(s.path, LoadOptions{s.max_pixels}));
  return with_camera(std::move(lf), camera);
}

}  // namespace lf
