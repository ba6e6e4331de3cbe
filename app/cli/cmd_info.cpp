// `lfview info`: what a lenslet image and its grid look like.
#include <cstdio>
#include <filesystem>
#include <memory>

#include "cli/commands.hpp"
#include "cli/light_field_options.hpp"
#include "lfview/image/image_io.hpp"
#include "lfview/render/light_field_source.hpp"
#include "lfview/synth/demo.hpp"
#include "lfview/synth/synth.hpp"
#include "lfview/util/error.hpp"
#include "lfview/util/paths.hpp"

namespace lfapp {

void register_info(CLI::App& app) {
  auto opts = std::make_shared<LightFieldOptions>();
  auto lens_map = std::make_shared<std::string>();
  auto save_camera = std::make_shared<std::string>();
  CLI::App* cmd = app.add_subcommand("info",
                                     "Print the image size, channels and bit depth of a light "
                                     "field, and with --mi or a camera file its micro-image grid.");
  add_light_field_options(cmd, *opts);
  cmd->add_option("--lens-types", *lens_map,
                  "Write each MI's lens type (0..2; 0 for single-focus arrays) to FILE.csv, one "
                  "line per MI row: the mask of a multi-focus array.")
      ->type_name("FILE.csv");
  cmd->add_option("--save-camera", *save_camera,
                  "Write the camera (from --camera FILE of any kind and the options) as an "
                  "lfview camera file (docs/camera-format.md).")
      ->type_name("FILE.camera.json");
  cmd->callback([opts, lens_map, save_camera] {
    const lf::LightFieldSource& src = opts->source;
    std::error_code ec;
    if (src.path != "demo" && src.pitch.empty() && src.camera_file.empty() &&
        !std::filesystem::is_regular_file(lf::camera_file_for(src.path), ec)) {
      if (!lens_map->empty() || !save_camera->empty())
        throw lf::InputError(std::string(lens_map->empty() ? "--save-camera" : "--lens-types") +
                             ": needs a grid: give --mi P or a camera file");
      // Without a camera there is no grid: the image's header says the rest.
      lf::require_input_file("FILE", src.path);
      if (!src.origin.empty())
        throw lf::InputError("--offset: applies with --mi only (the grid's origin)");
      const lf::ImageHeader h = lf::probe_image(src.path);
      std::printf("file:        %s\n", src.path.c_str());
      std::printf("size:        %d x %d pixels\n", h.width, h.height);
      std::printf("channels:    %d\n", h.channels);
      std::printf("bit depth:   %d\n", h.bits);
      std::printf(
          "grid:        give --mi P (the micro-image pitch) or a camera file for the grid\n");
      return;
    }
    // The grid follows from the image's size and the camera: only the header
    // is read (a 113 MB light field is never decoded to describe it).
    const lf::LightFieldSource source = light_field_source(*opts);
    const lf::Camera camera = lf::source_camera(source);
    lf::ImageHeader h;
    if (source.path == "demo") {
      const lf::LightField demo = lf::make_demo_light_field(source.demo_size);
      h = {demo.image.width(), demo.image.height(), demo.image.channels(), demo.image.bits()};
    } else {
      lf::require_input_file("FILE", source.path);
      h = lf::probe_image(source.path);
    }
    const lf::LensletGrid g(h.width, h.height, camera.grid);
    std::printf("file:        %s\n", source.path.c_str());
    std::printf("size:        %d x %d pixels\n", h.width, h.height);
    std::printf("channels:    %d\n", h.channels);
    std::printf("bit depth:   %d\n", h.bits);
    std::printf("MI pitch:    %.4g x %.4g pixels (block %d x %d)\n", g.spec().pitch_x,
                g.spec().pitch_y, g.mi_width(), g.mi_height());
    std::printf("grid origin: %.4g, %.4g\n", g.spec().origin_x, g.spec().origin_y);
    std::printf("grid:        %d rows x %d cols\n", g.rows(), g.cols());
    std::printf("flip:        %s\n", camera.flip ? "on (Keplerian)" : "off");
    const lf::GridSpec& s = g.spec();
    if (s.hexagonal())
      std::printf("layout:      hexagonal, %s staggered, %s ones shifted\n",
                  lf::stagger_word(s.stagger).c_str(), s.shift_odd ? "odd" : "even");
    if (s.rotation != 0) std::printf("rotation:    %.6g degrees\n", s.rotation);
    if (s.lens_types == 3)
      std::printf("lens types:  3, MIs (0, 0..2) are types %d, %d, %d\n", s.first_types[0],
                  s.first_types[1], s.first_types[2]);
    if (g.rectilinear())
      std::printf("unused:      %d px right, %d px bottom\n", g.margin_right(), g.margin_bottom());
    const lf::PointD c = g.mi_centre(0, 0);
    std::printf("MI (0, 0):   centre %.6g, %.6g (pixel-centre coordinates)\n", c.x, c.y);
    if (!lens_map->empty()) {
      std::vector<int> types(size_t(g.rows()) * g.cols());
      for (int i = 0; i < g.rows(); ++i)
        for (int j = 0; j < g.cols(); ++j) types[size_t(i) * g.cols() + j] = g.lens_type(i, j);
      lf::save_text_atomically(*lens_map, lf::synth::format_map_csv(g.rows(), g.cols(), types));
    }
    if (!save_camera->empty()) lf::save_camera_file(*save_camera, camera);
  });
}

}  // namespace lfapp
