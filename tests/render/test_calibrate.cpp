// lfview calibrate (docs/calibrate.md): the grid of synthetic cameras found
// from their images, rectangular and hexagonal, turned, flipped, with a white
// image; the real image's grid and flip; no periodic structure refused.
#include <doctest/doctest.h>

#include <cmath>
#include <filesystem>

#include "lfview/image/image_io.hpp"
#include "lfview/render/find_grid.hpp"
#include "lfview/synth/synth.hpp"
#include "lfview/util/error.hpp"
#include "support/run_command.hpp"

namespace {

lf::synth::Scene camera_scene(double d, bool hex, lf::Stagger st, double rotation, bool flip) {
  lf::synth::Scene s = lf::synth::make_preset("two-planes", {d, 26, 32});
  if (hex) {
    s.grid.layout = lf::GridLayout::Hexagonal;
    s.grid.stagger = st;
    lf::regular_hex_pitch(st, d, s.grid.pitch_x, s.grid.pitch_y);
  }
  s.grid.rotation = rotation;
  // Room for the turned grid's rows and columns to lean outwards.
  s.grid.origin_x = 24.3 + 30 * std::fabs(rotation);
  s.grid.origin_y = 19.6 + 30 * std::fabs(rotation);
  s.flip = flip;
  s.noise = 2;
  s.vignetting = 0.5;
  s.dead = {{3, 4}, {7, 11}, {10, 2}};
  return s;
}

}  // namespace

TEST_CASE("calibrate: synthetic cameras, their layout, grid and flip") {
  // With the white image every MI centre is within the 0.3 px; from
  // the lenslet image alone the layout and flip are right and the scene moves
  // the lattice by up to a pixel or so (docs/calibrate.md, "Accuracy").
  struct Case {
    double d;
    bool hex;
    lf::Stagger stagger;
    double rotation;
    bool flip;
  };
  const Case cases[] = {{31.3, false, lf::Stagger::Rows, 1.2, true},
                        {27, true, lf::Stagger::Rows, -0.7, false},
                        {29.5, true, lf::Stagger::Columns, 0.6, true},
                        {54.6, true, lf::Stagger::Rows, 1.9, false}};
  for (const Case& c : cases)
    for (const bool with_white : {true, false}) {
      CAPTURE(c.d);
      CAPTURE(c.hex);
      CAPTURE(with_white);
      const lf::synth::Scene s = camera_scene(c.d, c.hex, c.stagger, c.rotation, c.flip);
      const lf::synth::SynthResult r = lf::synth::generate(s);
      const lf::Image white = lf::synth::white_image(s);
      const lf::GridFinding f = lf::find_grid(r.lf.image, with_white ? &white : nullptr, "test");
      CHECK(f.camera.grid.hexagonal() == c.hex);
      if (c.hex) CHECK(f.camera.grid.stagger == c.stagger);
      CHECK(f.camera.flip == c.flip);
      CHECK(f.camera.grid.rotation == doctest::Approx(c.rotation).epsilon(0.05));
      const double worst = lf::synth::worst_centre_error(r.lf.grid, f.camera.grid);
      MESSAGE("worst MI centre error " << worst << " px, residual " << f.residual
                                       << " px, confidence " << f.confidence);
      CHECK(worst < (with_white ? 0.3 : 1.5));
      CHECK(f.confidence > 0.05);
    }
}

TEST_CASE("calibrate: a white image gives the lattice, the lenslet image the flip") {
  lf::synth::Scene s = camera_scene(27, true, lf::Stagger::Rows, 0.4, true);
  const lf::synth::SynthResult r = lf::synth::generate(s);
  const lf::Image white = lf::synth::white_image(s);
  const lf::GridFinding f = lf::find_grid(r.lf.image, &white, "test");
  CHECK(f.camera.grid.hexagonal());
  CHECK(f.camera.flip);
  CHECK(lf::synth::worst_centre_error(r.lf.grid, f.camera.grid) < 0.3);
}

TEST_CASE("calibrate: the real image (rectangular, flipped, pitch about 74.5)") {
  const std::string path = lftest::shared_path("data/real/plenopticjs-253a-crop.jpg");
  REQUIRE_MESSAGE(std::filesystem::exists(path), path << " is missing");
  const lf::GridFinding f = lf::find_grid(lf::load_image(path), nullptr, "real");
  CHECK_FALSE(f.camera.grid.hexagonal());
  CHECK(f.camera.flip);
  CHECK(f.seam_flipped < 0.6 * f.seam_plain);
  // Its README's measurement: 74.56 x 74.47, no measurable rotation.
  CHECK(std::fabs(f.camera.grid.pitch_x - 74.56) < 0.1);
  CHECK(std::fabs(f.camera.grid.pitch_y - 74.47) < 0.1);
  CHECK(std::fabs(f.camera.grid.rotation) < 0.1);
}

TEST_CASE("calibrate: the CLI writes the camera, no periodic structure is exit 2, one line") {
  const std::string dir = lftest::scratch_dir("calibrate_cli");
  REQUIRE(lftest::run_lfview({"synth", "plane", "-q", "--mi", "31", "--grid", "24x30", "--layout",
                              "hexagonal", "--vignetting", "0.5", "--white", "-o", dir + "/h.png"})
              .exit_code == 0);
  const lftest::CommandResult r =
      lftest::run_lfview({"calibrate", dir + "/h.png", "--white", dir + "/h-white.png", "-o",
                          dir + "/found.camera.json"});
  CHECK(r.exit_code == 0);
  CHECK(r.out.find("layout:      hexagonal") != std::string::npos);
  CHECK(r.out.find("confidence") != std::string::npos);
  const lf::Camera c = lf::load_camera_file(dir + "/found.camera.json");
  CHECK(c.grid.pitch_x == doctest::Approx(31).epsilon(0.01));
  // The all-in-focus ground truth is a picture, not a lenslet image.
  const lftest::CommandResult flat =
      lftest::run_lfview_expecting_one_line_error({"calibrate", dir + "/h-gt.png"});
  CHECK(flat.err.find("no periodic structure") != std::string::npos);
}
