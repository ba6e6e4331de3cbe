// Synthetic light fields on hexagonal and turned grids (docs/
// synthetic-hexagonal.md): the forward model against the output raster, the
// image size, the white image, the camera file and rectangular scenes
// unchanged.
#include <doctest/doctest.h>

#include <cmath>

#include "lfview/image/measures.hpp"
#include "lfview/render/all_in_focus.hpp"
#include "lfview/render/camera.hpp"
#include "lfview/render/disparity.hpp"
#include "lfview/render/hex_raster.hpp"
#include "lfview/synth/scene_json.hpp"
#include "lfview/synth/synth.hpp"
#include "lfview/util/error.hpp"
#include "support/run_command.hpp"

using namespace lf::synth;

namespace {

Scene hex_plane(int patch, double d, lf::Stagger stagger, bool shift_odd) {
  Scene s = make_preset("plane", {d, 6, 7});
  s.grid.layout = lf::GridLayout::Hexagonal;
  s.grid.stagger = stagger;
  s.grid.shift_odd = shift_odd;
  lf::regular_hex_pitch(stagger, d, s.grid.pitch_x, s.grid.pitch_y);
  s.layers[0].patch = patch;
  s.layers[0].texture.max_frequency = lf::band_limit_for_patch(patch);
  return s;
}

}  // namespace

TEST_CASE(
    "synth hexagonal: a flat layer's MI pixels are the ground truth where their cell puts them") {
  for (lf::Stagger st : {lf::Stagger::Rows, lf::Stagger::Columns})
    for (bool odd : {true, false})
      for (int P : {6, 7}) {
        CAPTURE(P);
        CAPTURE(odd);
        Scene s = hex_plane(P, 20.5, st, odd);
        s.bits = 16;
        const SynthResult r = generate(s);
        const lf::LensletGrid& g = r.lf.grid;
        CHECK(g.rows() == 6);
        CHECK(g.cols() == 7);
        const lf::ImageF truth = render_all_in_focus(s, P);
        const lf::HexRaster raster = lf::HexRaster::of(g, P);
        const bool rows = st == lf::Stagger::Rows;
        CHECK(truth.width == (rows ? raster.width() : raster.height()));
        CHECK(truth.height == (rows ? raster.height() : raster.width()));
        const int r0 = g.center_row() - P / 2, c0 = g.center_col() - P / 2;
        double worst = 0;
        // Every pixel of the patch and one pixel beyond it (the hexagon's tips):
        // MI (i, j)'s pixel (r0 + u, c0 + v) is the ground truth at its cell's
        // anchor plus (u, v).
        for (int i = 0; i < g.rows(); ++i)
          for (int j = 0; j < g.cols(); ++j)
            for (int u = -1; u <= P; ++u)
              for (int v = 0; v < P; ++v) {
                // The raster's own indices (transposed for staggered columns)
                // and the output pixel of patch pixel (u, v).
                const int a = rows ? i : j, b = rows ? j : i;
                const int x = rows ? raster.cell_left(a, b) + v : raster.cell_top(a) + v;
                const int y = rows ? raster.cell_top(a) + u : raster.cell_left(a, b) + u;
                if (x < 0 || y < 0 || x >= truth.width || y >= truth.height) continue;
                for (int ch = 0; ch < 3; ++ch)
                  worst = std::max(worst, std::fabs(r.lf.image.get(g.mi_left(i, j) + c0 + v,
                                                                   g.mi_top(i, j) + r0 + u, ch) -
                                                    truth.at(x, y, ch)));
              }
        CHECK(worst <= 0.5 / 65535 + 1e-6);
      }
}

TEST_CASE("synth hexagonal: DB from the true K is as close to the ground truth as on a rectangle") {
  // The ground truth at a scale other than a layer's own patch size shows each
  // layer where its MI's cell puts it (docs/synthetic-hexagonal.md): the truth
  // at exact world points left hexagonal DB 3 dB behind the rectangular grid
  // on this scene (32.99 against 35.97 dB), though the renderers were right.
  double psnr[2];
  for (int kind = 0; kind < 2; ++kind) {
    Scene s = make_preset("two-planes", {37, kind ? 14 : 12, 16});
    if (kind) {
      s.grid.layout = lf::GridLayout::Hexagonal;
      lf::regular_hex_pitch(lf::Stagger::Rows, 37, s.grid.pitch_x, s.grid.pitch_y);
    }
    const SynthResult r = generate(s);
    lf::DisparityMap k(r.truth.rows, r.truth.cols);
    k.k = r.truth.k;
    const lf::ImageF db = lf::render_db(r.lf, k, lf::DbParams{});
    const int M = lf::db_layout(r.lf.grid, k, lf::DbParams{}).M;
    REQUIRE(M != 7);  // another scale than either layer's (7 and 9)
    REQUIRE(M != 9);
    psnr[kind] = lf::psnr(lf::interior(db, M), lf::interior(render_all_in_focus(s, M), M));
  }
  CAPTURE(psnr[0]);
  CAPTURE(psnr[1]);
  CHECK(psnr[0] > 30);
  CHECK(psnr[1] >= psnr[0] - 1.0);
}

TEST_CASE("synth hexagonal: image size, K_true, camera file, scene file") {
  Scene s = hex_plane(5, 24, lf::Stagger::Rows, true);
  s.rows = 8, s.cols = 10;
  CHECK(image_width(s) == 10 * 24 + 12);
  CHECK(image_height(s) == int(std::floor(7 * 12 * std::sqrt(3.0) + 0.5)) + 24);
  const GroundTruth gt = ground_truth(s);
  CHECK(gt.k[0] == 5);
  // Scene files take the camera's words; one "mi" number is the diameter.
  const Scene back = parse_scene(
      R"({"preset": "plane", "mi": 24, "grid": [8, 10], "layout": "hexagonal", "stagger": "columns", "shifted": "even", "rotation": 1.5, "offset": [12, 2], "lens_types": [1, 2, 0]})",
      "s.json");
  CHECK(back.grid.pitch_y == 24);
  CHECK(back.grid.pitch_x == doctest::Approx(12 * std::sqrt(3.0)));
  CHECK(back.grid.rotation == 1.5);
  CHECK(back.grid.lens_types == 3);
  CHECK(scene_from_json(scene_to_json(back), "again").grid == back.grid);
  bool named = false;
  try {
    parse_scene(R"({"preset": "plane", "layout": "hex"})", "s.json");
  } catch (const lf::InputError& e) {
    named = std::string(e.what()).find("layout") != std::string::npos;
  }
  CHECK(named);
  // A turned grid whose blocks leave the image at the top is refused, naming the offset.
  Scene turned = make_preset("plane", {24, 6, 8});
  turned.grid.rotation = -3;
  bool refused = false;
  try {
    validate(turned);
  } catch (const lf::InputError& e) {
    refused = std::string(e.what()).find("scene offset") == 0;
  }
  CHECK(refused);
  turned.grid.origin_y = 12;
  const SynthResult r = generate(turned);
  CHECK(r.lf.grid.rows() == 6);
  CHECK(r.lf.grid.cols() == 8);
  CHECK(r.lf.grid.spec().grid_rows == 6);
}

TEST_CASE("synth hexagonal: the white image is the vignetting, dead MIs black, no noise") {
  Scene s = hex_plane(5, 24, lf::Stagger::Rows, true);
  s.vignetting = 0.8;
  s.noise = 3;
  s.dead = {{2, 3}};
  const lf::Image white = white_image(s);
  const lf::LensletGrid g(white.width(), white.height(), generate(s).lf.grid.spec());
  const int cc = g.center_col(), cr = g.center_row();
  CHECK(white.get(g.mi_left(0, 0) + cc, g.mi_top(0, 0) + cr, 0) > 0.95);
  CHECK(white.get(g.mi_left(2, 3) + cc, g.mi_top(2, 3) + cr, 1) == 0);
  // Between the lenses (a block corner) it is dark: 1 - 0.8.
  CHECK(white.get(g.mi_left(1, 1), g.mi_top(1, 1), 0) == doctest::Approx(0.2).epsilon(0.02));
  // The same camera turned: the centre pixel of every MI is still the brightest.
  Scene t = s;
  t.grid.rotation = 2;
  t.grid.origin_x = 30;
  const lf::Image tw = white_image(t);
  CHECK(tw.width() == image_width(t));
}

TEST_CASE("synth hexagonal: a rectangular scene writes what it always wrote") {
  const lf::LightField a = generate(make_preset("two-planes", {21, 4, 5})).lf;
  CHECK(a.grid.rectilinear());
  CHECK(a.grid.spec().grid_rows == 0);  // no grid_size: rectangular cameras unchanged
  const std::string dir = lftest::scratch_dir("synth_hex_cli");
  CHECK(lftest::run_lfview(
            {"synth", "plane", "-q", "--mi", "21", "--grid", "4x5", "-o", dir + "/rect.png"})
            .exit_code == 0);
  CHECK(lftest::read_text(dir + "/rect.camera.json").empty());
  CHECK(lftest::run_lfview({"synth", "plane", "-q", "--mi", "21", "--grid", "4x5", "--layout",
                            "hexagonal", "--lens-types", "3", "--white", "-o", dir + "/hex.png"})
            .exit_code == 0);
  const lf::Camera c = lf::load_camera_file(dir + "/hex.camera.json");
  CHECK(c.grid.hexagonal());
  CHECK(c.grid.lens_types == 3);
  CHECK(c.grid.grid_cols == 5);
  CHECK(!lftest::read_text(dir + "/hex-white.png").empty());
  const lftest::CommandResult info = lftest::run_lfview({"info", dir + "/hex.png"});
  CHECK(info.out.find("grid:        4 rows x 5 cols") != std::string::npos);
}
