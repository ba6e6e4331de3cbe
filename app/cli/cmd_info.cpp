// `lfview info`: what a lenslet image and its grid look like.
#include <cstdio>
#include <filesystem>
#include <memory>

#include "cli/commands.hpp"
#include "cli/light_field_options.hpp"
#include "lfview/image/image_io.hpp"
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
    const lf::LightField lf = open_light_field(*opts);
    const lf::LensletGrid& g = lf.grid;
    std::printf("file:        %s\n", opts->source.path.c_str());
    std::printf("size:        %d x %d pixels\n", lf.image.width(), lf.image.height());
    std::printf("channels:    %d\n", lf.image.channels());
    std::printf("bit depth:   %d\n", lf.image.bits());
    std::printf("MI pitch:    %.4g x %.4g pixels (block %d x %d)\n", g.spec().pitch_x,
                g.spec().pitch_y, g.mi_width(), g.mi_height());
    std::printf("grid origin: %.4g, %.4g\n", g.spec().origin_x, g.spec().origin_y);
    std::printf("grid:        %d rows x %d cols\n", g.rows(), g.cols());
    std::printf("flip:        %s\n", lf.flip ? "on (Keplerian)" : "off");
    std::printf("unused:      %d px right, %d px bottom\n", g.margin_right(), g.margin_bottom());
  });
}

}  // namespace lfapp
