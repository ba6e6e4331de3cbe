// Disparity estimation (spec section 5): the thesis's worked example, fast
// against reference, and the edge cases.
#include <doctest/doctest.h>

#include <cmath>
#include <random>

#include "lfview/render/disparity.hpp"
#include "lfview/render/reference.hpp"
#include "lfview/synth/demo.hpp"
#include "lfview/util/error.hpp"
#include "support/scenes.hpp"

namespace {

lf::DisparityParams params(int block, double alpha, int pov_row = 0, int pov_col = 0) {
  lf::DisparityParams p;
  p.block = block;
  p.alpha = alpha;
  p.view.pov_row = pov_row;
  p.view.pov_col = pov_col;
  return p;
}

// Fast and reference maps must be identical, element for element.
lf::DisparityMap check_identical(const lf::LightField& lf, const lf::DisparityParams& p) {
  const lf::DisparityMap fast = lf::estimate_disparity(lf, p);
  const lf::DisparityMap ref = lf::reference::estimate_disparity(lf, p);
  REQUIRE(fast.rows == lf.grid.rows());
  REQUIRE(fast.cols == lf.grid.cols());
  int differ = 0;
  for (size_t q = 0; q < fast.k.size(); ++q) differ += fast.k[q] != ref.k[q];
  CHECK_MESSAGE(differ == 0, differ << " of " << fast.k.size() << " micro images differ");
  return fast;
}

}  // namespace

TEST_CASE(
    "disparity: thesis fig. 32-35, 3x3 MIs of 7x7 shifted by one pixel, PoV at the centre, block "
    "3") {
  const lf::LightField lf = lftest::shifted_scene(3, 3, 7, 1);
  // Thesis row = col = 2 is the block's top-left: the block is centred on the
  // MI centre (3, 3), i.e. our PoV offset 0, 0.
  for (double alpha : {0.0, 0.0625}) {
    const lf::DisparityMap k = check_identical(lf, params(3, alpha));
    for (int v : k.k) CHECK(v == 1);
  }
}

TEST_CASE("disparity: a constant shift of 3 gives K = 3 everywhere, also off-centre and 16-bit") {
  for (int bits : {8, 16}) {
    const lf::LightField lf = lftest::shifted_scene(4, 5, 15, 3, 3, bits);
    for (double alpha : {0.0, 0.25}) {
      CHECK(check_identical(lf, params(5, alpha)).k == std::vector<int>(20, 3));
      CHECK(check_identical(lf, params(5, alpha, 1, -1)).k == std::vector<int>(20, 3));
    }
  }
}

TEST_CASE("disparity: fast equals reference on random light fields") {
  struct Case {
    int rows, cols, n, channels, bits, block;
  };
  const Case cases[] = {{5, 6, 11, 3, 8, 5},  {4, 4, 13, 1, 8, 3},  {3, 5, 9, 4, 8, 5},
                        {4, 3, 12, 2, 16, 5}, {3, 4, 10, 3, 16, 3}, {1, 6, 9, 3, 8, 3}};
  uint32_t seed = 1;
  for (const Case& c : cases)
    for (double alpha : {0.0, 0.0078125, 0.0625, 0.5, 1e6}) {
      CAPTURE(c.channels);
      CAPTURE(c.bits);
      CAPTURE(alpha);
      const lf::LightField lf =
          lftest::random_scene(c.rows, c.cols, c.n, c.channels, c.bits, seed++);
      check_identical(lf, params(c.block, alpha));
      check_identical(lf, params(c.block, alpha, 1, -1));
    }
}

TEST_CASE("disparity: fast equals reference on the synthetic demo, and finds its layers") {
  const lf::LightField lf = lf::make_demo_light_field({37, 8, 10});
  for (double alpha : {0.0, 0.0625}) {
    CAPTURE(alpha);
    const lf::DisparityMap k = check_identical(lf, params(0, alpha));
    // The background layer (patch size 7) at the top, the checker layer (11) left of the middle.
    CHECK(k.at(0, 0) == 7);
    CHECK(k.at(0, 5) == 7);
    CHECK(k.at(3, 2) == 11);
  }
}

TEST_CASE("disparity: fast equals reference on smooth synthetic scenes with many near-ties") {
  // Slowly varying 8-bit gradients quantised coarsely: many candidates tie
  // exactly, and alpha decides between SSDs that differ by a few units.
  for (int shift : {0, 1, 2}) {
    const lf::LightField lf =
        lftest::scene_from(5, 6, 13, 3, 8, [&](int i, int j, int r, int c, int ch) {
          return ((c + shift * j) / 3 + (r + shift * i) / 4 + ch) % 4 * 60;
        });
    for (double alpha : {0.0, 0.015625, 0.0625, 0.3}) check_identical(lf, params(5, alpha));
  }
}

TEST_CASE("disparity: flat image ties everywhere, K = 0") {
  const lf::LightField lf = lftest::flat_scene(4, 5, 9);
  for (double alpha : {0.0, 0.0625, 1e6})
    CHECK(check_identical(lf, params(3, alpha)).k == std::vector<int>(20, 0));
}

TEST_CASE("disparity: block equal to the MI size has only d = 0") {
  const lf::LightField lf = lftest::random_scene(3, 4, 9, 3, 8, 77);
  CHECK(check_identical(lf, params(9, 0.0625)).k == std::vector<int>(12, 0));
}

TEST_CASE("disparity: max-disparity limits the search (and changes the result)") {
  const lf::LightField lf = lftest::shifted_scene(4, 4, 15, 3);
  lf::DisparityParams p = params(5, 0.0);
  p.max_disparity = 2;
  const lf::DisparityMap k = check_identical(lf, p);
  for (int v : k.k) CHECK(v <= 2);
}

TEST_CASE("disparity: invalid parameters are one-line input errors") {
  const lf::LightField lf = lftest::random_scene(3, 3, 9, 3, 8, 5);
  CHECK_THROWS_AS(lf::estimate_disparity(lf, params(4, 0)), lf::InputError);   // even
  CHECK_THROWS_AS(lf::estimate_disparity(lf, params(11, 0)), lf::InputError);  // larger than the MI
  CHECK_THROWS_AS(lf::estimate_disparity(lf, params(-3, 0)), lf::InputError);
  CHECK_THROWS_AS(lf::estimate_disparity(lf, params(3, -0.5)), lf::InputError);
  CHECK_THROWS_AS(lf::estimate_disparity(lf, params(3, std::nan(""))), lf::InputError);
  CHECK_THROWS_AS(lf::estimate_disparity(lf, params(3, double(INFINITY))), lf::InputError);
  CHECK_THROWS_AS(lf::estimate_disparity(lf, params(5, 0, 3, 0)),
                  lf::InputError);  // block leaves the MI
  CHECK_THROWS_AS(lf::reference::estimate_disparity(lf, params(4, 0)), lf::InputError);
  const lf::LightField single = lftest::random_scene(1, 1, 9, 3, 8, 5);
  CHECK_THROWS_AS(lf::estimate_disparity(single, params(3, 0)), lf::InputError);
  CHECK_THROWS_AS(lf::reference::estimate_disparity(single, params(3, 0)), lf::InputError);
  try {
    lf::estimate_disparity(lf, params(4, 0));
  } catch (const lf::InputError& e) {
    const std::string m = e.what();
    CHECK(m.find("--block 4") != std::string::npos);
    CHECK(m.find('\n') == std::string::npos);
  }
}

TEST_CASE("disparity: default block is the largest odd <= 3/8 of the MI") {
  CHECK(lf::default_block(lf::LensletGrid(740, 740, {74, 74, 0, 0})) == 27);
  CHECK(lf::default_block(lf::LensletGrid(370, 370, {37, 37, 0, 0})) == 13);
  CHECK(lf::default_block(lf::LensletGrid(20, 20, {2, 2, 0, 0})) == 1);
}

TEST_CASE("disparity statistics as in thesis appendix B") {
  lf::DisparityMap k(2, 3);
  k.k = {7, 9, 7, 8, 9, 0};
  const lf::DisparityStats s = lf::disparity_stats(k);
  CHECK(s.min == 0);
  CHECK(s.max == 9);
  CHECK(s.mean == doctest::Approx(40.0 / 6));
  CHECK(s.median == doctest::Approx(7.5));
  CHECK(s.mode == 7);  // 7 and 9 both twice: the smaller wins
  double sq = 0;
  for (int v : k.k) sq += (v - 40.0 / 6) * (v - 40.0 / 6);
  CHECK(s.std == doctest::Approx(std::sqrt(sq / 6)));  // population standard deviation
}

TEST_CASE("disparity: fast equals reference on a fractional grid (pitch and origin)") {
  lf::LightField lf = lftest::random_scene(1, 1, 64, 3, 8, 31);  // a 64 x 64 image
  lf.grid = lf::LensletGrid(64, 64, lf::GridSpec{11.5, 12.25, 0.5, 1.0});
  REQUIRE(lf.grid.cols() == 5);
  for (double alpha : {0.0, 0.0625}) check_identical(lf, params(5, alpha));
}
