// The one light-field opener (lfview/render/light_field_source.hpp).
#include "lfview/render/light_field_source.hpp"

#include <filesystem>

#include "lfview/image/image_io.hpp"
#include "lfview/render/calibration_file.hpp"
#include "lfview/render/devignette.hpp"
#include "lfview/render/mi_stack.hpp"
#include "lfview/util/error.hpp"
#include "lfview/util/paths.hpp"

namespace lf {
namespace {

// --devignette needs the camera's model: checked before decoding
// (source_camera) and again for every camera the viewer applies (with_camera).
void require_vignetting_model(double vignetting) {
  if (!(vignetting > 0))
    throw InputError(
        "--devignette: the camera has no vignetting model (\"vignetting\" in its camera file, "
        "fitted by lfview calibrate); give --white FILE instead");
}

}  // namespace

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
    // Raytrix measures from the image centre and TLCT states the image size:
    // both need the image's size, read from its header only.
    const ImageSizeSource image_size = [&s]() -> ImageSize {
      if (s.path == "demo")
        return {s.demo_size.cols * s.demo_size.mi, s.demo_size.rows * s.demo_size.mi};
      require_input_file("FILE", s.path);
      const ImageHeader h = probe_image(s.path);
      return {h.width, h.height};
    };
    c = load_any_camera_file(file, image_size);
    have_pitch = true;
  }
  GridSpec& g = c.grid;
  if (!s.layout.empty()) g.layout = parse_layout(s.layout);
  if (!s.stagger.empty()) g.stagger = parse_stagger(s.stagger);
  if (!s.shifted.empty()) g.shift_odd = parse_shift_odd(s.shifted);
  if (!g.hexagonal() && (!s.stagger.empty() || !s.shifted.empty()))
    throw InputError(std::string(s.stagger.empty() ? "--shifted" : "--stagger") +
                     ": only for a hexagonal grid (--layout hexagonal)");
  if (!s.rotation.empty()) g.rotation = parse_rotation(s.rotation);
  if (!s.pitch.empty()) {
    parse_pitch(s.pitch, g.pitch_x, g.pitch_y, "--mi");
    // One number for a hexagonal grid is its micro-lens diameter.
    if (g.hexagonal() && s.pitch.find_first_of("xX") == std::string::npos)
      regular_hex_pitch(g.stagger, g.pitch_x, g.pitch_x, g.pitch_y);
    have_pitch = true;
  }
  if (!s.origin.empty()) parse_origin(s.origin, c.grid.origin_x, c.grid.origin_y, "--offset");
  if (s.flip) c.flip = *s.flip;
  // Devignetting's options (docs/devignetting.md), checked with the camera.
  if (!s.white.empty() && s.devignette)
    throw InputError("--white and --devignette: give one of them (docs/devignetting.md)");
  if (s.devignette) require_vignetting_model(c.vignetting);
  if (!s.white.empty()) require_input_file("--white", s.white);
  if (!have_pitch)
    throw InputError("--mi is required for '" + s.path +
                     "': the micro-image pitch in pixels (P or PxQ), or a camera file " +
                     std::filesystem::path(camera_file_for(s.path)).filename().string() +
                     " beside it, or --camera FILE");
  return c;
}

LightField with_camera(LightField lf, const Camera& camera) {
  // Devignetted by the model: from the decoded image, with the new grid.
  if (lf.undivided) lf.image = *lf.undivided, lf.undivided.reset();
  lf.grid = LensletGrid(lf.image.width(), lf.image.height(), camera.grid);
  lf.flip = camera.flip;
  lf.vignetting = camera.vignetting;
  attach_mi_stack(lf);  // hexagonal or rotated: read once, rendered from every tab
  if (lf.devignetted) {
    require_vignetting_model(lf.vignetting);
    if (lf.grid.rectilinear()) lf.undivided = std::make_shared<const Image>(lf.image);
    divide_by_model(lf, lf.vignetting);
  }
  return lf;
}

LightField open_light_field(const LightFieldSource& s) {
  const Camera camera = source_camera(s);  // bad camera values fail before decoding
  LightField lf;
  if (s.path == "demo")
    lf = make_demo_light_field(s.demo_size);
  else
    lf.image = (require_input_file("FILE", s.path), load_image(s.path, LoadOptions{s.max_pixels}));
  // Once (docs/devignetting.md): a white divides the image, before the stack of a
  // hexagonal or rotated grid is read from it; the model divides the image or that stack.
  if (!s.white.empty())
    lf.image =
        divided_by_white(lf.image, load_image(s.white, LoadOptions{s.max_pixels}), s.white, s.path);
  lf.devignetted = s.devignette;
  return with_camera(std::move(lf), camera);
}

}  // namespace lf
