// `lfview info`: what a lenslet image and its grid look like.
#include <cstdio>
#include <filesystem>
#include <memory>

#include "cli/commands.hpp"
#include "cli/light_field_options.hpp"
#include "lfview/image/image_io.hpp"
#include "lfview/render/light_field_source.hpp"
#include "lfview/synth/demo.hpp"
#include "lfview/util/error.hpp"
#include "lfview/util/paths.hpp"

namespace lfapp {

void register_info(CLI::App& app) {
  auto opts = std::make_shared<LightFieldOptions>();
  CLI::App* cmd = app.add_subcommand("info",
                                     "Print the image size, channels and bit depth of a light "
                                     "field, and with --mi its micro-image grid.");
  add_light_field_options(cmd, *opts);
  cmd->callback([opts] {
    const lf::LightFieldSource& src = opts->source;
    std::error_code ec;
    if (src.path != "demo" && src.pitch.empty() && src.camera_file.empty() &&
        !std::filesystem::is_regular_file(lf::camera_file_for(src.path), ec)) {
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
    std::printf("unused:      %d px right, %d px bottom\n", g.margin_right(), g.margin_bottom());
  });
}

}  // namespace lfapp
