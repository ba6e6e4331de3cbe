// Devignetting (docs/devignetting.md): a synthetic scene with vignetting 0.5
// divided by its white image, or by the fitted model, against the same scene
// with vignetting 0; no option: the decoded image; bad whites: one-line errors.
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <functional>
#include <string>
#include <vector>

#include "lfview/image/image_io.hpp"
#include "lfview/render/camera.hpp"
#include "lfview/render/devignette.hpp"
#include "lfview/render/disparity_cache.hpp"
#include "lfview/render/light_field_source.hpp"
#include "lfview/render/render.hpp"
#include "lfview/synth/synth.hpp"
#include "lfview/util/error.hpp"
#include "support/input_error.hpp"
#include "support/run_command.hpp"

namespace {

struct Difference {
  double mean = 0;
  int max = 0;
};

// Over the colour samples of two 8-bit images of one shape, in 8-bit steps.
Difference difference(const lf::Image& a, const lf::Image& b) {
  REQUIRE(a.width() == b.width());
  REQUIRE(a.height() == b.height());
  REQUIRE(a.channels() == b.channels());
  REQUIRE(a.bits() == 8);
  Difference d;
  const size_t n = a.sample_count();
  for (size_t i = 0; i < n; ++i) {
    const int e = std::abs(int(a.data8()[i]) - int(b.data8()[i]));
    d.mean += e, d.max = std::max(d.max, e);
  }
  d.mean /= double(n);
  return d;
}

lf::synth::Scene vignetted_scene(double vignetting) {
  lf::synth::Scene s = lf::synth::make_preset("two-planes", {25, 8, 10});
  s.noise = 0;
  s.vignetting = vignetting;
  s.dead = {{2, 3}};
  return s;
}

using lftest::error_of;

}  // namespace

TEST_CASE("devignetting: dividing by the white image restores the unvignetted scene") {
  const lf::synth::Scene s = vignetted_scene(0.5);
  const lf::Image vignetted = lf::synth::generate(s).lf.image;
  const lf::Image clean = lf::synth::generate(vignetted_scene(0)).lf.image;
  const lf::Image white = lf::synth::white_image(s);
  const lf::Image restored = lf::divided_by_white(vignetted, white, "w.png", "lf.png");
  const Difference before = difference(vignetted, clean), after = difference(restored, clean);
  MESSAGE("white: mean ", after.mean, " max ", after.max, " steps; without: mean ", before.mean,
          " max ", before.max);
  CHECK(after.max <= 3);  // docs/devignetting.md section 1: about 2 steps where g = 0.5
  CHECK(after.mean <= 0.75);
  CHECK(before.mean >= 10 * after.mean);
  // A white that is M everywhere is the identity.
  lf::Image full(white.width(), white.height(), 1, 16);
  std::fill(full.data16(), full.data16() + full.sample_count(), uint16_t(65535));
  CHECK(difference(lf::divided_by_white(vignetted, full, "w", "lf"), vignetted).max == 0);
}

TEST_CASE("devignetting: the fitted model, on the white or on the lenslet image itself") {
  const lf::synth::Scene s = vignetted_scene(0.5);
  const lf::LightField lf = lf::synth::generate(s).lf;
  const lf::Image clean = lf::synth::generate(vignetted_scene(0)).lf.image;
  lf::LightField white = lf;
  white.image = lf::synth::white_image(s);
  const lf::VignettingFit on_white = lf::fit_vignetting(white);
  const lf::VignettingFit on_image = lf::fit_vignetting(lf);
  MESSAGE("fitted strength: ", on_white.strength, " on the white (residual ", on_white.residual,
          "), ", on_image.strength, " on the image (residual ", on_image.residual, ")");
  CHECK(on_white.strength == doctest::Approx(0.5).epsilon(0.02));
  CHECK(on_white.residual < 0.01);
  CHECK(on_image.strength == doctest::Approx(0.5).epsilon(0.1));
  const lf::Image restored = lf::divided_by_model(lf.image, lf.grid, on_image.strength);
  const Difference before = difference(lf.image, clean), after = difference(restored, clean);
  MESSAGE("model: mean ", after.mean, " max ", after.max, " steps; without: mean ", before.mean);
  CHECK(after.mean <= 2);
  CHECK(before.mean >= 5 * after.mean);
  // The exact strength restores as well as the white does.
  CHECK(difference(lf::divided_by_model(lf.image, lf.grid, 0.5), clean).max <= 2);
}

TEST_CASE("devignetting: the model on a hexagonal, turned grid divides its micro-image stack") {
  auto scene = [](double vignetting) {
    lf::synth::Scene h = vignetted_scene(vignetting);
    h.grid.layout = lf::GridLayout::Hexagonal;
    lf::regular_hex_pitch(h.grid.stagger, 25, h.grid.pitch_x, h.grid.pitch_y);
    h.grid.rotation = 1;
    h.grid.origin_x = 10;
    h.grid.origin_y = 10;
    return h;
  };
  lf::LightField hex = lf::synth::generate(scene(0.5)).lf;
  const lf::LightField clean = lf::synth::generate(scene(0)).lf;
  REQUIRE(hex.stack);
  const lf::VignettingFit fit = lf::fit_vignetting(hex);
  MESSAGE("hexagonal, turned: fitted strength ", fit.strength);
  CHECK(fit.strength == doctest::Approx(0.5).epsilon(0.1));
  const Difference before = difference(hex.stack->image, clean.stack->image);
  const lf::Image decoded = hex.image;
  const auto map_before = lf::shared_disparity_cache().get(hex, lf::DisparityParams{});
  lf::divide_by_model(hex, fit.strength);
  // The cache keys what the estimator reads: the divided stack is another entry.
  CHECK(lf::shared_disparity_cache().get(hex, lf::DisparityParams{}) != map_before);
  const Difference after = difference(hex.stack->image, clean.stack->image);
  MESSAGE("hexagonal stack: mean ", after.mean, " steps; without: mean ", before.mean);
  CHECK(after.mean <= 1.5);
  CHECK(before.mean >= 10 * after.mean);
  CHECK(difference(hex.image, decoded).max == 0);  // the lenslet image itself is left as it is
  CHECK(error_of([&] {
          lf::divided_by_model(hex.image, hex.grid, 0.5);
        }).find("--devignette: the vignetting model is defined on rectangular") == 0);
}

TEST_CASE("devignetting: dark white pixels give 0, never a division blow-up") {
  const lf::synth::Scene s = vignetted_scene(1.0);  // black at every rim, dead MI (2, 3)
  const lf::LightField lf = lf::synth::generate(s).lf;
  lf::Image white = lf::synth::white_image(s);
  white.data8()[0] = 0;  // a zero white pixel over a bright image pixel
  lf::Image bright = lf.image;
  std::fill(bright.data8(), bright.data8() + bright.sample_count(), uint8_t(200));
  const lf::Image out = lf::divided_by_white(bright, white, "w", "lf");
  CHECK(out.data8()[0] == 0);
  const lf::Image modelled = lf::divided_by_model(bright, lf.grid, 1.0);
  CHECK(modelled.data8()[0] == 0);  // the block corner: gain 0
  // The middle of MI (0, 0) keeps its value; the rest saturates at most.
  const int mid = (lf.grid.mi_top(0) + lf.grid.mi_height() / 2) * bright.width() +
                  lf.grid.mi_left(0) + lf.grid.mi_width() / 2;
  CHECK(int(modelled.data8()[size_t(mid) * 3]) == 200);
  lf::LightField restored = lf;
  restored.image = out;
  const lf::ImageF ssp = lf::render_ssp(restored, lf::SspParams{{0, 0, false}, 5});
  CHECK(
      std::all_of(ssp.pixels.begin(), ssp.pixels.end(), [](float v) { return std::isfinite(v); }));
  // A white black everywhere is refused.
  lf::Image black(white.width(), white.height(), 3, 8);
  CHECK(error_of([&] {
          lf::divided_by_white(bright, black, "b.png", "lf");
        }).find("--white 'b.png': channel 0 is black everywhere") == 0);
}

TEST_CASE("devignetting from the command line: --white, --devignette after calibrate, errors") {
  const std::string dir = lftest::scratch_dir("devignette_cli");
  const std::string lf = dir + "/v.png", white = dir + "/v-white.png";
  REQUIRE(lftest::run_lfview({"synth", "two-planes", "-q", "--mi", "25", "--grid", "12x16",
                              "--vignetting", "0.5", "--white", "-o", lf})
              .exit_code == 0);
  // No option: the decoded file, sample for sample.
  lf::LightFieldSource src;
  src.path = lf;
  src.pitch = "25";
  const lf::Image plain = lf::open_light_field(src).image;
  CHECK(difference(plain, lf::load_image(lf)).max == 0);
  src.white = white;
  CHECK(difference(lf::open_light_field(src).image, plain).mean > 1);

  const auto render = [&](std::vector<std::string> extra, const std::string& out) {
    std::vector<std::string> args = {"render", lf, "--mi", "25", "--algo", "ssp", "-o", out};
    args.insert(args.end(), extra.begin(), extra.end());
    return lftest::run_lfview(args);
  };
  CHECK(render({}, dir + "/plain.png").exit_code == 0);
  CHECK(render({"--white", white}, dir + "/white.png").exit_code == 0);
  CHECK(lftest::read_text(dir + "/plain.png") != lftest::read_text(dir + "/white.png"));

  // calibrate fits the model and writes it; --devignette then divides by it.
  const lftest::CommandResult cal =
      lftest::run_lfview({"calibrate", lf, "--white", white, "-o", dir + "/found.camera.json"});
  REQUIRE(cal.exit_code == 0);
  const size_t at = cal.out.find("vignetting:  ");
  REQUIRE(at != std::string::npos);
  CHECK(std::stod(cal.out.substr(at + 13)) == doctest::Approx(0.5).epsilon(0.01));
  CHECK(lftest::read_text(dir + "/found.camera.json").find("\"vignetting\"") != std::string::npos);
  CHECK(lftest::run_lfview({"render", lf, "--camera", dir + "/found.camera.json", "--devignette",
                            "--algo", "ssp", "-o", dir + "/model.png"})
            .exit_code == 0);

  // Errors: one line, exit 2.
  REQUIRE(lftest::run_lfview({"synth", "plane", "-q", "--mi", "25", "--grid", "4x5", "--white",
                              "-o", dir + "/small.png"})
              .exit_code == 0);
  const lftest::CommandResult size = lftest::run_lfview_expecting_one_line_error(
      {"render", lf, "--mi", "25", "--white", dir + "/small-white.png", "-o", dir + "/x.png"});
  CHECK(size.err.find("125x100, but the lenslet image") != std::string::npos);
  CHECK(size.err.find("is 400x300") != std::string::npos);
  const lftest::CommandResult none = lftest::run_lfview_expecting_one_line_error(
      {"depth", lf, "--mi", "25", "--devignette", "-o", dir + "/k.csv"});
  CHECK(none.err.find("--devignette: the camera has no vignetting model") != std::string::npos);
  const lftest::CommandResult both = lftest::run_lfview_expecting_one_line_error(
      {"info", lf, "--camera", dir + "/found.camera.json", "--devignette", "--white", white});
  CHECK(both.err.find("--white and --devignette: give one of them") != std::string::npos);
  const std::vector<std::string> names = lftest::names_in(dir);  // nothing partial written
  CHECK(std::find(names.begin(), names.end(), "x.png") == names.end());
  CHECK(std::find(names.begin(), names.end(), "k.csv") == names.end());
}

TEST_CASE("devignetting follows the camera: a new camera divides the decoded image again, once") {
  // The viewer's camera edits go through lf::with_camera; the model must then
  // be divided out for the new grid, from the decoded pixels.
  const std::string dir = lftest::scratch_dir("devignette_camera");
  for (const bool hex : {false, true}) {
    CAPTURE(hex);
    lf::synth::Scene s = vignetted_scene(0.5);
    if (hex) {
      s.grid.layout = lf::GridLayout::Hexagonal;
      lf::regular_hex_pitch(s.grid.stagger, 25, s.grid.pitch_x, s.grid.pitch_y);
      s.grid.rotation = 1;
      s.grid.origin_x = 10;
      s.grid.origin_y = 10;
    }
    const lf::synth::SynthResult r = lf::synth::generate(s);
    const std::string path = dir + (hex ? "/h.png" : "/r.png");
    lf::save_image(path, r.lf.image);
    lf::Camera camera = lf::camera_of(r.lf);
    camera.vignetting = 0.5;
    const std::string camera_path = dir + (hex ? "/h.camera.json" : "/r.camera.json");
    lf::save_camera_file(camera_path, camera);
    lf::LightFieldSource src;
    src.path = path;
    src.camera_file = camera_path;
    src.devignette = true;
    const lf::LightField opened = lf::open_light_field(src);
    CHECK(lf::camera_of(opened) == camera);  // what "Save camera file" writes keeps the model
    auto read = [&](const lf::LightField& lf) -> const lf::Image& {
      return hex ? lf.stack->image : lf.image;  // what the renderers read
    };
    lf::Camera moved = camera;
    moved.grid.origin_x += 1;
    const lf::LightField back = lf::with_camera(lf::with_camera(opened, moved), camera);
    CHECK(difference(read(back), read(opened)).max == 0);
    src.devignette = false;
    const lf::LightField plain = lf::open_light_field(src);
    CHECK(difference(read(plain), read(opened)).mean > 1);
    // A camera without a model cannot stay devignetted.
    lf::Camera none = camera;
    none.vignetting = 0;
    CHECK(error_of([&] {
            lf::with_camera(opened, none);
          }).find("--devignette: the camera has no") == 0);
  }
}
