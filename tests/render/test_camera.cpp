// The camera model: one per light field, read and written the same way
// (texts, JSON, the camera file beside the image), and lf::render taking the
// flip from the light field for every algorithm.
#include <doctest/doctest.h>

#include <functional>

#include "lfview/image/image_io.hpp"
#include "lfview/render/algorithms.hpp"
#include "lfview/render/camera.hpp"
#include "lfview/render/light_field_source.hpp"
#include "lfview/synth/demo.hpp"
#include "lfview/util/error.hpp"
#include "support/input_error.hpp"
#include "support/run_command.hpp"

namespace {

using lftest::error_of;

}  // namespace

TEST_CASE("camera: pitch and origin texts, and JSON, round-trip, bad values name what is valid") {
  double px = 0, py = 0;
  lf::parse_pitch("74.56x74.47", px, py);
  CHECK(px == 74.56);
  CHECK(py == 74.47);
  lf::parse_pitch("37", px, py);
  CHECK(px == 37);
  CHECK(py == 37);
  CHECK(error_of([&] { lf::parse_pitch("0.5", px, py); }).find("--mi '0.5'") == 0);
  CHECK(error_of([&] { lf::parse_pitch("3e9", px, py); }).find("1..65535") != std::string::npos);
  double ox = 0, oy = 0;
  lf::parse_origin("1.25,71", ox, oy);
  CHECK(ox == 1.25);
  CHECK(oy == 71);
  CHECK(error_of([&] { lf::parse_origin("1,x", ox, oy); }).find("--offset '1,x'") == 0);

  const lf::Camera c{{74.56, 74.47, 1.25, 71}, true};
  CHECK(lf::pitch_text(c.grid) == "74.56x74.47");
  CHECK(lf::origin_text(c.grid) == "1.25,71");
  CHECK(lf::camera_from_json(lf::camera_to_json(c), "x") == c);
  CHECK(lf::camera_from_json(nlohmann::json{{"mi_pitch", 74}}, "x").grid.pitch_y == 74);
  // The one JSON reader's messages: "SOURCE: PLACE: expected WHAT, got VALUE".
  CHECK(error_of([] {
          lf::camera_from_json(nlohmann::json{{"flip", 1}}, "x");
        }) == "x: mi_pitch: missing: the micro-image pitch in pixels, [x, y] or one number");
  CHECK(error_of([] {
          lf::camera_from_json(nlohmann::json{{"mi_pitch", 9}, {"flip", nullptr}}, "x");
        }) == "x: flip: expected true or false, got null");
  CHECK(error_of([] {
          lf::camera_from_json(nlohmann::json{{"mi_pitch", {9, 0.5}}}, "x");
        }) == "x: mi_pitch[1]: expected a number 1..65535, got 0.5");
  CHECK(error_of([] {
          lf::camera_from_json(nlohmann::json{{"mi_pitch", 9}, {"grid_origin", {1}}}, "x");
        }) == "x: grid_origin: expected an array of 2 elements, got an array of 1");
  CHECK(error_of([] {
          lf::camera_from_json(nlohmann::json{{"mi_pitch", "9"}}, "x");
        }).find("x: mi_pitch: expected a pitch in pixels 1..65535, [x, y] or one number") == 0);
}

TEST_CASE(
    "camera: NAME.camera.json beside the image is picked up, --camera and options override it") {
  const std::string dir = lftest::scratch_dir("camera_file");
  const std::string png = dir + "/lf.png";
  lf::save_png(png, lf::make_demo_light_field({10, 3, 4}).image);  // 40x30
  lf::LightFieldSource s;
  s.path = png;
  CHECK(error_of([&] { lf::open_light_field(s); }).find("lf.camera.json beside it") !=
        std::string::npos);

  CHECK(lf::camera_file_for(png) == dir + "/lf.camera.json");
  lf::save_camera_file(lf::camera_file_for(png), {{10, 10, 0, 0}, true});
  lf::LightField l = lf::open_light_field(s);
  CHECK(l.grid.cols() == 4);
  CHECK(l.flip);
  s.flip = false;
  s.pitch = "20";
  l = lf::open_light_field(s);
  CHECK(l.grid.cols() == 2);
  CHECK_FALSE(l.flip);

  lf::save_camera_file(dir + "/other.json", {{5, 5, 0, 0}, false});
  s = {};
  s.path = png;
  s.camera_file = dir + "/other.json";
  CHECK(lf::open_light_field(s).grid.cols() == 8);

  lftest::write_text(dir + "/bad.json",
                     R"({"lfview_camera": 1, "mi_pitch": [10, 10], "pitch": 3})");
  s.camera_file = dir + "/bad.json";
  CHECK(error_of([&] { lf::open_light_field(s); }).find("pitch: unknown key") != std::string::npos);
  lftest::write_text(dir + "/bad.json", R"({"mi_pitch": [10, 10]})");
  CHECK(error_of([&] { lf::open_light_field(s); }).find("\"lfview_camera\": 1 is required") !=
        std::string::npos);
  // The one JSON reader: line and column of a syntax error, a key given twice.
  lftest::write_text(dir + "/bad.json", "{\"lfview_camera\": 1,\n \"mi_pitch\": [10, 10],}");
  CHECK(error_of([&] {
          lf::open_light_field(s);
        }).find(dir + "/bad.json: not valid JSON: line 2") == 0);
  lftest::write_text(dir + "/bad.json", R"({"lfview_camera": 1, "flip": true, "flip": false})");
  CHECK(error_of([&] { lf::open_light_field(s); }).find("the key \"flip\" appears twice") !=
        std::string::npos);
}

TEST_CASE("camera: lf::render takes the flip from the light field for every algorithm") {
  lf::LightField plain = lf::make_demo_light_field({15, 4, 5});
  lf::LightField flipped = plain;
  flipped.flip = true;
  for (lf::Algorithm a : {lf::Algorithm::AV, lf::Algorithm::SSP, lf::Algorithm::SSPB,
                          lf::Algorithm::DM, lf::Algorithm::DB}) {
    CAPTURE(lf::algorithm_name(a));
    lf::RenderSettings s;
    s.algorithm = a;
    s.patch = 3;
    s.block = 5;
    lf::RenderSettings asked = s;
    asked.view.flip = true;  // ignored: the camera says
    CHECK(lf::max_abs_difference(lf::render(plain, asked), lf::render(plain, s)) == 0);
    // The camera's flip reaches the renderer.
    lf::RenderSettings low = s;
    low.view.flip = true;
    if (a == lf::Algorithm::SSP)
      CHECK(lf::max_abs_difference(lf::render(flipped, s), lf::render_ssp(plain, {low.view, 3})) ==
            0);
    if (a != lf::Algorithm::AV)  // AV's single centre pixel is its own mirror on odd MIs
      CHECK(lf::max_abs_difference(lf::render(flipped, s), lf::render(plain, s)) > 0);
  }
}
