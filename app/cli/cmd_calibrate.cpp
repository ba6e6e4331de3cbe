// `lfview calibrate`: the camera of a lenslet image found from the image
// itself (docs/calibrate.md), written as lfview's camera file.
#include <cstdio>
#include <memory>

#include "cli/commands.hpp"
#include "lfview/image/image_io.hpp"
#include "lfview/render/devignette.hpp"
#include "lfview/render/find_grid.hpp"
#include "lfview/util/error.hpp"
#include "lfview/util/paths.hpp"

namespace lfapp {

void register_calibrate(CLI::App& app) {
  struct Options {
    std::string path, white, output;
    unsigned long long max_pixels = 1ull << 28;
  };
  auto o = std::make_shared<Options>();
  CLI::App* cmd = app.add_subcommand(
      "calibrate",
      "Find a lenslet image's camera by itself (docs/calibrate.md): layout, pitches, rotation, "
      "origin and flip, with a confidence and the fit's residual; writes a camera file.");
  cmd->add_option("FILE", o->path, "Lenslet image (PNG, JPEG, TIFF, BMP, TGA).")
      ->required()
      ->type_name("");
  cmd->add_option("--white", o->white,
                  "A white image of the same camera (a uniform scene): the lattice is found on "
                  "it; the flip still on FILE.")
      ->type_name("WHITE");
  cmd->add_option("-o,--output", o->output,
                  "The camera file to write (docs/camera-format.md), e.g. NAME.camera.json beside "
                  "the image so that every command picks it up. Default: print only.")
      ->type_name("CAMERA.json");
  cmd->callback([o] {
    lf::require_input_file("FILE", o->path);
    if (!o->output.empty()) lf::require_output_file("-o", o->output);
    const lf::Image image = lf::load_image(o->path, lf::LoadOptions{o->max_pixels});
    lf::Image white;
    if (!o->white.empty()) {
      lf::require_input_file("--white", o->white);
      white = lf::load_image(o->white, lf::LoadOptions{o->max_pixels});
      lf::require_white_size(white, image, o->white, o->path);
    }
    lf::GridFinding f =
        lf::find_grid(image, o->white.empty() ? nullptr : &white, "FILE '" + o->path + "'");
    const lf::GridSpec& g = f.camera.grid;
    const lf::LensletGrid grid(image.width(), image.height(), g);
    std::printf("layout:      %s", lf::layout_word(g.layout).c_str());
    if (g.hexagonal())
      std::printf(", %s staggered, %s ones shifted", lf::stagger_word(g.stagger).c_str(),
                  g.shift_odd ? "odd" : "even");
    std::printf("\nMI pitch:    %.4f x %.4f pixels\n", g.pitch_x, g.pitch_y);
    std::printf("rotation:    %.4f degrees\n", g.rotation);
    std::printf("grid origin: %.3f, %.3f (%d rows x %d cols)\n", g.origin_x, g.origin_y,
                grid.rows(), grid.cols());
    std::printf("flip:        %s (seam ratio %.3f unflipped, %.3f flipped)\n",
                f.camera.flip ? "on" : "off", f.seam_plain, f.seam_flipped);
    std::printf("fit:         %d of %d MIs kept, residual %.3f px, confidence %.2f\n", f.kept,
                f.measured, f.residual, f.confidence);
    // The vignetting model (docs/devignetting.md section 3), on the white when given.
    lf::LightField measured;
    measured.image = o->white.empty() ? image : white;
    measured.grid = grid;
    const lf::VignettingFit v = lf::fit_vignetting(measured);
    if (v.strength >= 0.005) f.camera.vignetting = v.strength;
    std::printf("vignetting:  %.3f (fit residual %.1f %%)%s\n", v.strength, 100 * v.residual,
                v.strength >= 0.005 ? "" : ", no model written");
    if (!o->output.empty()) {
      lf::save_camera_file(o->output, f.camera);
      std::printf("wrote %s\n", o->output.c_str());
    }
  });
}

}  // namespace lfapp
