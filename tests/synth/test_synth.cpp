// The synthetic forward model (shared/spec/synthetic.md) against the
// renderers it must agree with, its ground truth and its determinism.
#include <doctest/doctest.h>
#include <tbb/global_control.h>

#include <algorithm>
#include <cmath>

#include "lfview/image/measures.hpp"
#include "lfview/render/algorithms.hpp"
#include "lfview/synth/demo.hpp"
#include "lfview/synth/synth.hpp"
#include "lfview/util/error.hpp"

using namespace lf::synth;

namespace {

Scene one_plane(int patch, double pitch = 21, int rows = 6, int cols = 8) {
  Scene s = make_preset("plane", {pitch, rows, cols});
  s.layers[0].patch = patch;
  s.layers[0].texture.max_frequency = lf::band_limit_for_patch(patch);
  return s;
}

uint64_t fnv(const lf::Image& im) {
  uint64_t h = 1469598103934665603ull;
  const size_t n = im.byte_size();
  const uint8_t* d = im.bits() == 16 ? reinterpret_cast<const uint8_t*>(im.data16()) : im.data8();
  for (size_t i = 0; i < n; ++i) h = (h ^ d[i]) * 1099511628211ull;
  return h;
}

bool same_samples(const lf::Image& a, const lf::Image& b) {
  return a.width() == b.width() && a.height() == b.height() && a.channels() == b.channels() &&
         fnv(a) == fnv(b);
}

lf::ImageF ssp(const lf::LightField& lf, int patch, bool flip) {
  lf::RenderSettings s;
  s.algorithm = lf::Algorithm::SSP;
  s.patch = patch;
  s.view.flip = flip;
  return lf::render(lf, s);
}

}  // namespace

TEST_CASE("synth: one plane, SSP with its patch size equals the ground truth at that scale") {
  for (int P : {5, 8, 9})
    for (bool flip : {false, true})
      for (int bits : {8, 16}) {
        CAPTURE(P);
        CAPTURE(flip);
        CAPTURE(bits);
        Scene s = one_plane(P);
        s.flip = flip;
        s.bits = bits;
        const SynthResult r = generate(s);
        const lf::ImageF out = ssp(r.lf, P, flip), truth = render_all_in_focus(s, P);
        // Exact up to the quantisation of the lenslet samples.
        CHECK(lf::max_abs_difference(out, truth) <= 0.5 / r.lf.image.max_value() + 1e-6);
        CHECK(lf::psnr(lf::interior(out, P), lf::interior(truth, P)) > 45);
      }
}

TEST_CASE("synth: fractional pitch and origin, grey and RGBA keep SSP equal to the ground truth") {
  Scene s = one_plane(7, 20.5);
  s.grid.pitch_y = 19.25;
  s.grid.origin_x = 1.5;
  s.grid.origin_y = 3;
  for (int channels : {1, 2, 4}) {
    s.channels = channels;
    const SynthResult r = generate(s);
    CHECK(r.lf.grid.rows() == s.rows);
    CHECK(r.lf.grid.cols() == s.cols);
    CHECK(lf::max_abs_difference(ssp(r.lf, 7, false), render_all_in_focus(s, 7)) <=
          0.5 / 255 + 1e-6);
    if (channels == 2 || channels == 4)
      CHECK(r.lf.image.get(30, 30, channels - 1) == 1.0);  // opaque
  }
}

TEST_CASE("synth: AV equals the ground truth at scale 1 for an odd patch size") {
  const Scene s = one_plane(9);
  lf::RenderSettings av;
  av.algorithm = lf::Algorithm::AV;
  CHECK(lf::max_abs_difference(lf::render(generate(s).lf, av), render_all_in_focus(s, 1)) <=
        0.5 / 255 + 1e-6);
}

TEST_CASE("synth: a slanted layer of constant odd patch size is the fronto-parallel model") {
  Scene a = one_plane(9), b = a;
  b.layers[0].slanted = true;
  b.layers[0].patch_left = b.layers[0].patch_right = 9;
  const lf::ImageF fa = lf::to_float(generate(a).lf.image), fb = lf::to_float(generate(b).lf.image);
  CHECK(lf::max_abs_difference(fa, fb) <= 1.0 / 255 + 1e-6);  // the same up to rounding
}

TEST_CASE("synth: ground-truth K follows the layers") {
  const Scene two = make_preset("two-planes", {37, 24, 32});
  const GroundTruth gt = ground_truth(two);
  CHECK(gt.at(12, 19) == 11);  // the disc's centre: the front layer
  CHECK(gt.at(0, 0) == 7);
  CHECK(gt.at(23, 31) == 7);
  const Scene slant = make_preset("slanted", {37, 4, 32});
  const GroundTruth gs = ground_truth(slant);
  CHECK(gs.at(2, 0) == 7);
  CHECK(gs.at(2, 31) == 11);
  for (int j = 1; j < 32; ++j) CHECK(gs.at(2, j) >= gs.at(2, j - 1));
  // Rounded half up: P(X) = 7 + 4 X / 32 at X = j + 0.5.
  for (int j = 0; j < 32; ++j) CHECK(gs.at(1, j) == int(std::floor(7 + 4 * (j + 0.5) / 32 + 0.5)));
  CHECK(max_patch(two) == 11);
}

TEST_CASE("synth: textured reference blocks") {
  const GroundTruth plane = ground_truth(make_preset("plane", {37, 4, 5}));
  CHECK(plane.block == 13);
  CHECK(std::count(plane.textured.begin(), plane.textured.end(), 1) == 20);
  Scene flat = make_preset("plane", {37, 4, 5});
  flat.layers[0].texture.kind = lf::TextureKind::Constant;
  const GroundTruth none = ground_truth(flat);
  CHECK(std::count(none.textured.begin(), none.textured.end(), 1) == 0);
}

TEST_CASE(
    "synth: determinism - same seed same bytes whatever the schedule, other seed other image") {
  Scene s = make_preset("portrait", {21, 6, 8});
  s.noise = 3;
  s.vignetting = 0.4;
  const SynthResult a = generate(s);
  lf::Image serial;
  {
    tbb::global_control one(tbb::global_control::max_allowed_parallelism, 1);
    serial = generate(s).lf.image;
  }
  CHECK(same_samples(a.lf.image, generate(s).lf.image));
  CHECK(same_samples(a.lf.image, serial));
  Scene t = s;
  t.seed = 2;
  CHECK_FALSE(same_samples(a.lf.image, generate(t).lf.image));
  t.noise = 0;  // the seed changes the textures too, not only the noise
  Scene u = s;
  u.noise = 0;
  CHECK_FALSE(same_samples(generate(u).lf.image, generate(t).lf.image));
}

TEST_CASE("synth: the demo preset is the foundation's demo, byte for byte") {
  CHECK(fnv(lf::make_demo_light_field().image) == 0xe841a2fa45b3e65bull);
  CHECK(fnv(lf::make_demo_light_field({21, 5, 7}).image) == 0x499590b131868fe2ull);
}

TEST_CASE("synth: noise has the asked standard deviation") {
  Scene clean = make_preset("plane", {21, 8, 10}), noisy = clean;
  noisy.noise = 10;
  const lf::ImageF a = lf::to_float(generate(clean).lf.image),
                   b = lf::to_float(generate(noisy).lf.image);
  double sum = 0, sq = 0;
  size_t n = 0;
  for (size_t k = 0; k < a.pixels.size(); ++k) {
    if (a.pixels[k] < 0.15f || a.pixels[k] > 0.85f) continue;  // away from clipping
    const double d = (b.pixels[k] - a.pixels[k]) * 255.0;
    sum += d, sq += d * d, ++n;
  }
  REQUIRE(n > 10000);
  CHECK(std::fabs(sum / n) < 0.3);
  CHECK(std::sqrt(sq / n) ==
        doctest::Approx(std::sqrt(100 + 1.0 / 6)).epsilon(0.05));  // noise + rounding
}

TEST_CASE("synth: vignetting darkens towards the rim, dead micro images are black") {
  Scene s = make_preset("plane", {21, 3, 4});
  Scene v = s;
  v.vignetting = 1;
  v.dead = {{1, 2}};
  const SynthResult a = generate(s), b = generate(v);
  const int c = 10;  // the MI centre
  CHECK(b.lf.image.get(c, c, 0) == a.lf.image.get(c, c, 0));
  CHECK(b.lf.image.get(0, 0, 0) == 0.0);  // a corner, beyond min(w, h) / 2
  CHECK(b.lf.image.get(c, 2, 1) < a.lf.image.get(c, 2, 1) + 1e-9);
  for (int y = 21; y < 42; ++y)
    for (int x = 42; x < 63; ++x) CHECK(b.lf.image.get(x, y, 0) == 0.0);
  CHECK(b.truth.textured[1 * 4 + 2] == 0);
  CHECK(b.truth.at(1, 2) == s.layers[0].patch);  // K_true stays the scene's
}

TEST_CASE("synth: the thesis size resolves to 72 x 96 micro images of 74 px") {
  const Scene s = make_preset("portrait", {74, 72, 96});
  CHECK(image_width(s) == 7104);
  CHECK(image_height(s) == 5328);
  const lf::LensletGrid g(image_width(s), image_height(s), s.grid);
  CHECK(g.rows() == 72);
  CHECK(g.cols() == 96);
  CHECK(max_patch(s) == 23);
}

TEST_CASE("synth: invalid scenes are one-line input errors") {
  Scene s = make_preset("two-planes", {21, 4, 5});
  auto message = [](const Scene& bad) {
    try {
      validate(bad);
    } catch (const lf::InputError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  Scene a = s;
  a.layers[0].patch = 0;
  CHECK(message(a).find("layers[0].patch") != std::string::npos);
  Scene b = s;
  b.layers[1].mask = b.layers[0].mask;
  CHECK(message(b).find("back layer") != std::string::npos);
  Scene c = s;
  c.dead = {{4, 0}};
  CHECK(message(c).find("dead") != std::string::npos);
  Scene d = s;
  d.bits = 12;
  CHECK(message(d).find("bits") != std::string::npos);
  Scene e = s;
  e.rows = 100000;
  e.cols = 1000;
  CHECK(message(e).find("2^28") != std::string::npos);
  CHECK_THROWS_AS(make_preset("nope"), lf::InputError);
  CHECK_THROWS_AS(generate(a), lf::InputError);
}

TEST_CASE("synth: map CSV is one line per MI row") {
  CHECK(format_map_csv(2, 3, {1, 2, 3, 4, 5, 6}) == "1,2,3\n4,5,6\n");
}
