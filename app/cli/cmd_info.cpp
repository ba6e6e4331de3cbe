// `lfview info`: what a lenslet image and its grid look like.
#include <cstdio>
#include <memory>

#include "cli/commands.hpp"
#include "cli/light_field_options.hpp"

namespace lfapp {

void register_info(CLI::App& app) {
  auto opts = std::make_shared<LightFieldOptions>();
  CLI::App* cmd = app.add_subcommand("info", "Print the image size, bit depth and micro-image grid of a light field.");
  add_light_field_options(cmd, *opts);
  cmd->callback([opts] {
    const lf::LightField lf = open_light_field(*opts);
    const lf::LensletGrid& g = lf.grid;
    std::printf("file:        %s\n", opts->source.path.c_str());
    std::printf("size:        %d x %d pixels\n", lf.image.width(), lf.image.height());
    std::printf("channels:    %d\n", lf.image.channels());
    std::printf("bit depth:   %d\n", lf.image.bits());
    std::printf("MI pitch:    %.4g x %.4g pixels (block %d x %d)\n", g.spec().pitch_x, g.spec().pitch_y,
                g.mi_width(), g.mi_height());
    std::printf("grid origin: %.4g, %.4g\n", g.spec().origin_x, g.spec().origin_y);
    std::printf("grid:        %d rows x %d cols\n", g.rows(), g.cols());
    std::printf("flip:        %s\n", lf.flip ? "on (Keplerian)" : "off");
    std::printf("unused:      %d px right, %d px bottom\n", g.margin_right(), g.margin_bottom());
  });
}

}  // namespace lfapp
