// Cursor-to-MI mapping of the viewer's status bar (core/lfview/mi_lookup.hpp).
#include <doctest/doctest.h>

#include "lfview/view/mi_lookup.hpp"

TEST_CASE("locate_mi on an integer grid is plain division") {
  const lf::LensletGrid g(74 * 4, 74 * 3, lf::GridSpec{74, 74, 0, 0});
  const auto hit = lf::locate_mi(g, 74 * 2 + 5, 74 + 73);
  REQUIRE(hit);
  CHECK(hit->row == 1);
  CHECK(hit->col == 2);
  CHECK(hit->r == 73);
  CHECK(hit->c == 5);
}

TEST_CASE("locate_mi agrees with the rounded block positions of a fractional grid") {
  const lf::LensletGrid g(2000, 1500, lf::GridSpec{74.56, 74.47, 3.3, 1.7});
  for (int y = 0; y < g.image_height(); y += 7)
    for (int x = 0; x < g.image_width(); x += 5) {
      // Brute force: the MI whose block contains (x, y), if any.
      int bi = -1, bj = -1;
      for (int i = 0; i < g.rows(); ++i)
        if (g.mi_top(i) <= y && y < g.mi_top(i) + g.mi_height()) bi = i;
      for (int j = 0; j < g.cols(); ++j)
        if (g.mi_left(j) <= x && x < g.mi_left(j) + g.mi_width()) bj = j;
      const auto hit = lf::locate_mi(g, x, y);
      if (bi < 0 || bj < 0) {
        CHECK_FALSE(hit);
        continue;
      }
      REQUIRE(hit);
      CHECK(hit->row == bi);
      CHECK(hit->col == bj);
      CHECK(hit->r == y - g.mi_top(bi));
      CHECK(hit->c == x - g.mi_left(bj));
    }
}

TEST_CASE("locate_mi: gaps between blocks, the origin margin and outside pixels hit nothing") {
  const lf::LensletGrid g(400, 300, lf::GridSpec{74.5, 74.5, 2, 2});
  CHECK_FALSE(lf::locate_mi(g, 0, 10));    // left of the origin
  CHECK_FALSE(lf::locate_mi(g, 10, 1));    // above it
  CHECK_FALSE(lf::locate_mi(g, -1, -1));   // outside the image
  CHECK_FALSE(lf::locate_mi(g, 399, 10));  // right of the last whole MI
  // Block 0 covers columns 2..75, block 1 starts at floor(2 + 74.5 + 0.5) = 77: column 76 is a gap.
  CHECK(lf::locate_mi(g, 75, 10));
  CHECK_FALSE(lf::locate_mi(g, 76, 10));
  CHECK(lf::locate_mi(g, 77, 10)->col == 1);
}

TEST_CASE("locate_cell maps rendering pixels to the MI that produced them") {
  const lf::LensletGrid g(37 * 32, 37 * 24, lf::GridSpec{37, 37, 0, 0});
  const auto hit = lf::locate_cell(g, 7, 7 * 31 + 6, 7 * 23);
  REQUIRE(hit);
  CHECK(hit->row == 23);
  CHECK(hit->col == 31);
  CHECK(hit->r == 0);
  CHECK(hit->c == 6);
  CHECK_FALSE(lf::locate_cell(g, 7, 7 * 32, 0));
  CHECK_FALSE(lf::locate_cell(g, 7, -1, 0));
}
