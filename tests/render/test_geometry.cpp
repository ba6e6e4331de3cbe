// Grid geometry of spec section 1: nearest-integer MI corners that never
// accumulate error, whole blocks only, validated parameters.
#include <doctest/doctest.h>

#include <cmath>

#include "lfview/render/geometry.hpp"
#include "lfview/util/error.hpp"

TEST_CASE("integer pitch and origin give the plain tiling") {
  const lf::LensletGrid g(7104, 5328, {74, 74, 0, 0});  // the thesis data
  CHECK(g.rows() == 72);
  CHECK(g.cols() == 96);
  CHECK(g.mi_width() == 74);
  CHECK(g.center_row() == 37);
  for (int j = 0; j < 96; ++j) CHECK(g.mi_left(j) == 74 * j);
  CHECK(g.margin_right() == 0);
  const lf::LensletGrid o(100, 60, {10, 10, 3, 5});
  CHECK(o.cols() == 9);  // 3 + 9*10 + 10 > 100
  CHECK(o.rows() == 5);
  CHECK(o.mi_left(2) == 23);
  CHECK(o.mi_top(1) == 15);
}

TEST_CASE("fractional pitches round each corner to the nearest pixel without drift") {
  const lf::LensletGrid g(2619, 2919, {74.56, 74.47, 1.25, 71.0});
  CHECK(g.mi_width() == 74);
  CHECK(g.mi_height() == 74);
  for (int j = 0; j < g.cols(); ++j) CHECK(g.mi_left(j) == int(std::floor(1.25 + j * 74.56 + 0.5)));
  for (int i = 0; i < g.rows(); ++i) CHECK(g.mi_top(i) == int(std::floor(71.0 + i * 74.47 + 0.5)));
  CHECK(g.mi_left(g.cols() - 1) + 74 <= 2619);
  CHECK(g.mi_left(g.cols()) + 74 > 2619);  // exactly the whole blocks
  CHECK(g.cols() == 35);
  CHECK(g.rows() == 38);
}

TEST_CASE("blocks and the PoV: origins, fit checks, largest odd block") {
  const lf::LensletGrid g(74 * 3, 74 * 2, {74, 74, 0, 0});
  CHECK(lf::block_origin(g, {}, 27).row == 37 - 13);
  CHECK(lf::block_origin(g, {2, -3, false}, 10).col == 37 - 3 - 5);
  CHECK(lf::largest_odd_block(g, {}) == 73);  // centre 37: 36 pixels above, 36 below
  CHECK(lf::largest_odd_block(g, {5, 0, false}) == 2 * 31 + 1);
  CHECK_NOTHROW(lf::require_block_fits(g, {0, 0, false}, 74, "x"));
  CHECK_THROWS_AS(lf::require_block_fits(g, {1, 0, false}, 74, "x"), lf::InputError);
  CHECK_THROWS_AS(lf::require_block_fits(g, {}, 75, "x"), lf::InputError);
  CHECK_THROWS_AS(lf::require_block_fits(g, {}, 0, "x"), lf::InputError);
}

TEST_CASE("invalid grids are InputErrors") {
  CHECK_THROWS_AS(lf::LensletGrid(100, 100, {0.5, 10, 0, 0}), lf::InputError);
  CHECK_THROWS_AS(lf::LensletGrid(100, 100, {NAN, 10, 0, 0}), lf::InputError);
  CHECK_THROWS_AS(lf::LensletGrid(100, 100, {10, 10, -1, 0}), lf::InputError);
  CHECK_THROWS_AS(lf::LensletGrid(100, 100, {101, 10, 0, 0}), lf::InputError);
  CHECK_THROWS_AS(lf::LensletGrid(100, 100, {50, 50, 60, 0}), lf::InputError);
  CHECK_NOTHROW(lf::LensletGrid(100, 100, {100, 100, 0, 0}));
}
