// Scene files (docs/scene-format.md): round trips and error messages.
#include <doctest/doctest.h>

#include <fstream>
#include <sstream>

#include "lfview/synth/scene_json.hpp"
#include "lfview/util/error.hpp"

using namespace lf::synth;

namespace {

std::string error_of(const std::string& text) {
  try {
    parse_scene(text, "s.json");
  } catch (const lf::InputError& e) {
    return e.what();
  }
  return "";
}

bool same_image(const Scene& a, const Scene& b) {
  const lf::Image x = generate(a).lf.image, y = generate(b).lf.image;
  if (x.byte_size() != y.byte_size()) return false;
  for (size_t i = 0; i < x.byte_size(); ++i)
    if (x.data8()[i] != y.data8()[i]) return false;
  return true;
}

}  // namespace

TEST_CASE("scene json: every preset round-trips through the file format") {
  for (const std::string& name : preset_names()) {
    CAPTURE(name);
    Scene s = make_preset(name, {15, 3, 4});
    s.noise = 2;
    s.dead = {{1, 1}};
    s.flip = true;
    const Scene back = parse_scene(scene_to_json(s).dump(), "round-trip");
    CHECK(scene_to_json(back) == scene_to_json(s));
    CHECK(same_image(s, back));
  }
}

TEST_CASE("scene json: a hand-written scene with defaults") {
  const Scene s = parse_scene(R"({
    "mi": 21, "grid": [4, 6],
    "layers": [
      {"patch": 7, "texture": {"kind": "glyphs", "seed": 4}, "mask": [{"shape": "disc", "cx": 3, "cy": 2, "r": 1.5}]},
      {"patch_left": 4, "patch_right": 6, "texture": {"kind": "rings"}},
      {"patch": 3}
    ]})",
                              "hand.json");
  CHECK(s.rows == 4);
  CHECK(s.cols == 6);
  CHECK(s.layers.size() == 3);
  CHECK(s.layers[0].texture.max_frequency == doctest::Approx(7 / 4.0));  // band-limited by default
  CHECK(s.layers[1].slanted);
  CHECK(s.layers[1].texture.kind == lf::TextureKind::Rings);
  CHECK(s.layers[2].texture.kind == lf::TextureKind::Noise);
  CHECK(generate(s).truth.at(2, 3) == 7);
}

TEST_CASE("scene json: a preset with overrides, and a sidecar reads back") {
  const Scene s = parse_scene(R"({"preset": "portrait", "mi": 21, "grid": [6, 8], "noise": 1.5,
                                  "generated": {"anything": 1}})",
                              "p.json");
  CHECK(s.grid.pitch_x == 21);
  CHECK(s.layers.size() == 3);
  CHECK(s.noise == 1.5);
  CHECK(s.layers[0].patch == preset_patch(21, 0.30));
}

TEST_CASE("scene json: errors name the file and the field") {
  CHECK(error_of("{").find("s.json: not valid JSON") == 0);
  CHECK(error_of(R"({"layers": [{"patch": 3}], "layerz": 1})").find("layerz: unknown key") !=
        std::string::npos);
  CHECK(error_of(R"({"layers": [{"patch": 3}, {"patch": "x"}]})")
            .find("layers[1].patch: expected an integer") != std::string::npos);
  CHECK(error_of(R"({"layers": [{"patch": 3, "mask": [{"shape": "star"}]}, {"patch": 2}]})")
            .find("layers[0].mask[0].shape") != std::string::npos);
  CHECK(error_of(R"({"layers": [{"patch": 3, "texture": {"kind": "fur"}}]})")
            .find("layers[0].texture.kind") != std::string::npos);
  CHECK(error_of(R"({"layers": [{"patch": 3, "mask": [{"shape": "disc", "r": 1}]}]})")
            .find("back layer") != std::string::npos);
  CHECK(error_of(R"({"mi": 21})").find("layers: missing") != std::string::npos);
  CHECK(error_of(R"({"grid": [2, 0], "layers": [{"patch": 3}]})").find("grid") !=
        std::string::npos);
  CHECK(error_of(R"({"preset": "moon"})").find("preset 'moon'") != std::string::npos);
  CHECK(error_of(R"({"layers": [{"patch_left": 3}]})").find("patch_right") != std::string::npos);
  CHECK_THROWS_AS(load_scene("/nonexistent/scene.json"), lf::InputError);
}

TEST_CASE("scene json: numbers are range-checked before any conversion, with their place") {
  // Each of these was undefined behaviour (a double cast to int) or a silent wrap.
  CHECK(error_of(R"({"layers": [{"patch": 1e20}]})") ==
        "s.json: layers[0].patch: expected an integer 1..4096, got 1e+20");
  CHECK(error_of(R"({"layers": [{"patch": 3.5}]})") ==
        "s.json: layers[0].patch: expected an integer 1..4096, got 3.5");
  CHECK(error_of(R"({"layers": [{"patch_left": 1e300, "patch_right": 3}]})") ==
        "s.json: layers[0].patch_left: expected a number 1..4096, got 1e+300");
  CHECK(error_of(R"({"grid": [1e20, 4], "layers": [{"patch": 3}]})") ==
        "s.json: grid[0]: expected an integer 1..100000, got 1e+20");
  CHECK(error_of(R"({"channels": 4294967299, "layers": [{"patch": 3}]})") ==
        "s.json: channels: expected an integer 1..4, got 4294967299");
  CHECK(error_of(R"({"dead": [[1, 1e300]], "layers": [{"patch": 3}]})") ==
        "s.json: dead[0][1]: expected an integer 0..100000, got 1e+300");
  CHECK(error_of(R"({"seed": -1, "layers": [{"patch": 3}]})") ==
        "s.json: seed: expected an integer 0..18446744073709551615, got -1");
  CHECK(error_of(R"({"preset": "plane", "mi": 1e300})") ==
        "s.json: mi: expected a number 1..4096, got 1e+300");
  CHECK(error_of(R"({"preset": "plane", "mi": [1e300, 3]})").find("mi 1e+300") !=
        std::string::npos);
  CHECK(error_of(R"({"seed": 1e400, "layers": [{"patch": 3}]})")
            .find("s.json: seed: the number 1e400 is too large") == 0);
  CHECK(error_of(R"({"flip": null, "layers": [{"patch": 3}]})") ==
        "s.json: flip: expected true or false, got null");
  // One number type: an integral 3.0 is the integer 3, as in sessions and plans.
  CHECK(parse_scene(R"({"layers": [{"patch": 3.0}]})", "s.json").layers[0].patch == 3);
}

TEST_CASE("scene json: a preset's size is checked before its patch sizes are derived") {
  CHECK_THROWS_WITH_AS(make_preset("plane", PresetSize{1e300, 4, 4}),
                       doctest::Contains("the micro-image pitch must be 1..4096"), lf::InputError);
  CHECK_THROWS_WITH_AS(make_preset("plane", PresetSize{37, 0, 4}),
                       doctest::Contains("rows and cols must be 1..100000"), lf::InputError);
}

TEST_CASE("scene json: the examples of docs/scene-format.md parse") {
  std::ifstream in(std::string(LFVIEW_SOURCE_DIR) + "/docs/scene-format.md");
  std::stringstream ss;
  ss << in.rdbuf();
  const std::string doc = ss.str();
  int examples = 0;
  for (size_t at = doc.find("```json\n"); at != std::string::npos;
       at = doc.find("```json\n", at + 1)) {
    const size_t begin = at + 8, end = doc.find("```", begin);
    const std::string text = doc.substr(begin, end - begin);
    CAPTURE(text);
    const Scene s = parse_scene(text, "docs example");
    CHECK(!s.layers.empty());
    ++examples;
  }
  CHECK(examples == 2);
}
