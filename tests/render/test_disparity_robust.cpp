// The robust estimator (docs/robust-estimator.md): fast against reference
// (integer map, sub-pixel map and confidence identical), accuracy on clean
// shifted scenes, textureless MIs filled from their neighbours, and the
// thesis method untouched by the new parameter.
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>

#include "lfview/render/disparity.hpp"
#include "lfview/render/reference.hpp"
#include "lfview/synth/synth.hpp"
#include "lfview/util/error.hpp"
#include "support/scenes.hpp"

namespace {

lf::DisparityParams robust(int block = 0, int pov_row = 0, int pov_col = 0,
                           lf::DisparitySearch search = lf::DisparitySearch::Auto) {
  lf::DisparityParams p;
  p.method = lf::DisparityMethod::Robust;
  p.block = block;
  p.view.pov_row = pov_row;
  p.view.pov_col = pov_col;
  p.search = search;
  return p;
}

// Tolerance 0: the sums are exact integers and every double after them is
// computed by the same code in the same order.
lf::DisparityMap check_identical(const lf::LightField& lf, const lf::DisparityParams& p) {
  const lf::DisparityMap fast = lf::estimate_disparity(lf, p);
  const lf::DisparityMap ref = lf::reference::estimate_disparity(lf, p);
  REQUIRE(fast.k.size() == size_t(lf.grid.rows()) * lf.grid.cols());
  REQUIRE(fast.subpixel.size() == fast.k.size());
  REQUIRE(fast.confidence.size() == fast.k.size());
  int differ = 0;
  for (size_t q = 0; q < fast.k.size(); ++q)
    differ += fast.k[q] != ref.k[q] || fast.subpixel[q] != ref.subpixel[q] ||
              fast.confidence[q] != ref.confidence[q];
  CHECK_MESSAGE(differ == 0, differ << " of " << fast.k.size() << " micro images differ");
  for (size_t q = 0; q < fast.k.size(); ++q) {
    CHECK(std::abs(fast.subpixel[q] - fast.k[q]) <= 0.5);
    CHECK(fast.confidence[q] >= 0);
    CHECK(fast.confidence[q] <= 1);
  }
  return fast;
}

}  // namespace

TEST_CASE("robust disparity: method names parse, anything else is a one-line error") {
  CHECK(lf::parse_disparity_method("thesis") == lf::DisparityMethod::Thesis);
  CHECK(lf::parse_disparity_method("robust") == lf::DisparityMethod::Robust);
  CHECK(lf::disparity_method_name(lf::DisparityMethod::Robust) == "robust");
  try {
    lf::parse_disparity_method("sgm");
    FAIL("no error");
  } catch (const lf::InputError& e) {
    CHECK(std::string(e.what()).find("valid: thesis") != std::string::npos);
  }
}

TEST_CASE("robust disparity: fast equals reference on random light fields") {
  struct Case {
    int rows, cols, n, channels, bits, block;
  };
  // The last two take the fast path's 64-bit sums (8-bit, B*B*Cc > 2201) and
  // its 128-bit products (16-bit, B = 37, RGB).
  const Case cases[] = {{5, 6, 11, 3, 8, 5},  {4, 4, 13, 1, 8, 3},  {3, 5, 9, 4, 8, 5},
                        {4, 3, 12, 2, 16, 5}, {3, 4, 10, 3, 16, 3}, {1, 6, 9, 3, 8, 3},
                        {2, 3, 31, 3, 8, 29}, {2, 2, 37, 3, 16, 37}};
  uint32_t seed = 7;
  for (const Case& c : cases) {
    CAPTURE(c.channels);
    CAPTURE(c.bits);
    CAPTURE(c.block);
    lf::LightField lf = lftest::random_scene(c.rows, c.cols, c.n, c.channels, c.bits, seed++);
    for (bool flip : {false, true}) {
      CAPTURE(flip);
      lf.flip = flip;
      check_identical(lf, robust(c.block));
      check_identical(lf, robust(c.block, 0, 0, lf::DisparitySearch::Full));
      if (c.block + 2 <= c.n) check_identical(lf, robust(c.block, 1, -1));
    }
  }
}

TEST_CASE("robust disparity: a flipped camera is searched the other way") {
  // A shifted plane as a Keplerian camera records it: every MI rotated by
  // 180 degrees, so a point moves by +3 towards the right neighbour.
  const int n = 15, shift = 3;
  lf::LightField lf = lftest::scene_from(4, 5, n, 3, 8, [&](int i, int j, int r, int c, int ch) {
    return lftest::texture_value((n - 1 - c) + shift * j, (n - 1 - r) + shift * i, ch, 255);
  });
  lf.flip = true;
  CHECK(check_identical(lf, robust(5)).k == std::vector<int>(20, shift));
  lf.flip = false;  // the wrong direction finds no match at 3
  CHECK(check_identical(lf, robust(5)).k != std::vector<int>(20, shift));
}

TEST_CASE(
    "robust disparity: fast equals reference on the synthetic presets, with noise and "
    "vignetting, and finds the layers") {
  for (const std::string name : {"two-planes", "portrait", "slanted"})
    for (double noise : {0.0, 2.0}) {
      CAPTURE(name);
      CAPTURE(noise);
      lf::synth::Scene s = lf::synth::make_preset(name, {37, 6, 8});
      s.noise = noise;
      s.vignetting = noise > 0 ? 0.5 : 0;
      const lf::synth::SynthResult r = lf::synth::generate(s);
      const lf::DisparityMap k = check_identical(r.lf, robust());
      int textured = 0, exact = 0;
      for (size_t q = 0; q < k.k.size(); ++q)
        if (r.truth.textured[q]) ++textured, exact += k.k[q] == r.truth.k[q];
      REQUIRE(textured > 0);
      MESSAGE(name << " noise " << noise << ": K exact on " << exact << " of " << textured);
      CHECK(exact >= 0.85 * textured);  // a floor against regressions; the bench has the figures
      // Section 8: no sub-pixel offset at a depth edge.
      for (int i = 0; i < k.rows; ++i)
        for (int j = 0; j < k.cols; ++j) {
          bool edge = false;
          for (int a = std::max(0, i - 1); a <= std::min(k.rows - 1, i + 1); ++a)
            for (int b = std::max(0, j - 1); b <= std::min(k.cols - 1, j + 1); ++b)
              edge |= std::abs(k.at(a, b) - k.at(i, j)) >= 2;
          if (edge) CHECK(k.subpixel[size_t(i) * k.cols + j] == k.at(i, j));
        }
    }
}

TEST_CASE("robust disparity: a constant shift gives that K everywhere, 8 and 16 bits") {
  for (int bits : {8, 16}) {
    const lf::LightField lf = lftest::shifted_scene(4, 5, 15, 3, 3, bits);
    const lf::DisparityMap k = check_identical(lf, robust(5));
    CHECK(k.k == std::vector<int>(20, 3));
  }
}

TEST_CASE("robust disparity: one textured plane, 8 and 16 bits: its K everywhere, confidently") {
  // White noise (shifted_scene) leaves the colour-similarity weights few
  // pixels to match on (section 3); a band-limited texture, as a lens
  // records, gives every MI a confident K.
  for (int bits : {8, 16}) {
    lf::synth::Scene s = lf::synth::make_preset("plane", {37, 6, 8});
    s.bits = bits;
    const lf::synth::SynthResult r = lf::synth::generate(s);
    const lf::DisparityMap k = check_identical(r.lf, robust());
    CHECK(k.k == r.truth.k);
    for (double c : k.confidence) CHECK(c > 0.9);
  }
}

TEST_CASE("robust disparity: a textureless MI takes its confident neighbours' K") {
  // A shifted plane of disparity 3 with MI (2, 2) painted flat grey: its data
  // term is zero (omega = 0), so SGM carries K = 3 in from the neighbours.
  const lf::LightField lf =
      lftest::scene_from(5, 5, 15, 3, 8, [](int i, int j, int r, int c, int ch) {
        return i == 2 && j == 2 ? 128 : lftest::texture_value(c + 3 * j, r + 3 * i, ch, 255);
      });
  const lf::DisparityMap k = check_identical(lf, robust(5));
  CHECK(k.at(2, 2) == 3);
  CHECK(k.confidence[2 * 5 + 2] == 0);
  CHECK(k.confidence[0] > 0);
}

TEST_CASE("robust disparity: a flat image has K = 0 and no confidence anywhere") {
  const lf::DisparityMap k = check_identical(lftest::flat_scene(4, 5, 9), robust(3));
  CHECK(k.k == std::vector<int>(20, 0));
  for (double c : k.confidence) CHECK(c == 0);
}

TEST_CASE("robust disparity: default block is the largest odd <= MI/6, the thesis default stays") {
  const lf::LightField lf = lftest::flat_scene(2, 2, 74);
  CHECK(lf::resolve(lf.grid, robust()).block == 11);
  CHECK(lf::resolve(lf.grid, lf::DisparityParams{}).block == 27);
}

TEST_CASE("robust disparity: the thesis method fills no sub-pixel map or confidence") {
  const lf::LightField lf = lftest::shifted_scene(3, 4, 11, 2);
  lf::DisparityParams p;
  p.block = 3;
  const lf::DisparityMap k = lf::estimate_disparity(lf, p);
  CHECK(k.subpixel.empty());
  CHECK(k.confidence.empty());
}

namespace {

// A textured disc in front of a flat (constant) wall: the wall's MIs have no
// texture, so the robust method skips their search.
lf::synth::Scene disc_before_flat_wall(double mi, int rows, int cols) {
  lf::synth::Scene s;
  s.grid = {mi, mi, 0, 0};
  s.rows = rows, s.cols = cols;
  const int front = lf::synth::preset_patch(mi, 0.30), back = lf::synth::preset_patch(mi, 0.19);
  lf::synth::Layer disc;
  disc.patch = front;
  disc.texture = {lf::TextureKind::Noise, 5, lf::band_limit_for_patch(front), {1.0, 0.8, 0.6}};
  lf::synth::Shape d;
  d.kind = lf::synth::ShapeKind::Disc;
  d.cx = cols * 0.5, d.cy = rows * 0.5, d.r = rows * 0.3;
  disc.mask = {d};
  lf::synth::Layer wall;
  wall.patch = back;
  wall.texture = {lf::TextureKind::Constant, 1, 1.0, {0.5, 0.6, 0.7}};
  s.layers = {disc, wall};
  return s;
}

bool same_outputs(const lf::DisparityMap& a, const lf::DisparityMap& b) {
  return a.k == b.k && a.subpixel == b.subpixel && a.confidence == b.confidence;
}

}  // namespace

TEST_CASE("robust disparity: the automatic bound leaves K unchanged on the presets") {
  // docs/robust-estimator.md section 6: the bounded search and the full one
  // agree wherever the scene lies inside the bound (every preset, clean and
  // noisy with vignetting); the bench reports the same on the bench's sizes.
  for (const std::string& name : lf::synth::preset_names())
    for (double noise : {0.0, 2.0}) {
      CAPTURE(name);
      CAPTURE(noise);
      lf::synth::Scene s = lf::synth::make_preset(name, {74, 6, 9});
      s.noise = noise;
      s.vignetting = noise > 0 ? 0.5 : 0;
      const lf::synth::SynthResult r = lf::synth::generate(s);
      const lf::DisparityMap bounded = lf::estimate_disparity(r.lf, robust());
      const lf::DisparityMap full =
          lf::estimate_disparity(r.lf, robust(0, 0, 0, lf::DisparitySearch::Full));
      CHECK(full.search_lo == 0);
      CHECK(bounded.search_hi - bounded.search_lo < full.search_hi);  // it did bound
      CHECK(bounded.k == full.k);
    }
}

TEST_CASE("robust disparity: skipping textureless MIs changes no output, and is what it skips") {
  const lf::synth::SynthResult r = lf::synth::generate(disc_before_flat_wall(37, 8, 10));
  lf::DisparityParams no_skip = robust();
  no_skip.skip_textureless = false;
  const lf::DisparityMap skipped = check_identical(r.lf, robust());
  const lf::DisparityMap searched = check_identical(r.lf, no_skip);
  CHECK(skipped.textureless > 10);  // the wall's MIs
  CHECK(skipped.textureless < 80);
  CHECK(same_outputs(skipped, searched));
}
