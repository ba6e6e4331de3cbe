// The colour-mapped picture of a disparity map and its legend.
#include <doctest/doctest.h>

#include <array>
#include <cmath>
#include <set>

#include "lfview/render/disparity_io.hpp"

namespace {

std::array<int, 3> pixel(const lf::Image& im, int x, int y) {
  const uint8_t* p = im.data8() + (size_t(y) * im.width() + x) * 3;
  return {p[0], p[1], p[2]};
}

std::array<int, 3> expected(double t) {
  double c[3];
  lf::disparity_colour(t, c);
  return {int(std::lround(c[0] * 255)), int(std::lround(c[1] * 255)), int(std::lround(c[2] * 255))};
}

}  // namespace

TEST_CASE("disparity picture: cells in the colour of their K, a swatch per K in the legend") {
  lf::DisparityMap k(2, 3);
  k.k = {3, 4, 5, 5, 4, 3};
  const lf::Image im = lf::disparity_picture(k);
  REQUIRE(im.channels() == 3);
  REQUIRE(im.bits() == 8);
  // Cells of at most 32 pixels after an 8-pixel margin.
  CHECK(pixel(im, 8 + 16, 8 + 16) == expected(0.0));       // K 3: the smallest
  CHECK(pixel(im, 8 + 32 + 16, 8 + 16) == expected(0.5));  // K 4
  CHECK(pixel(im, 8 + 64 + 16, 8 + 16) == expected(1.0));  // K 5: the largest
  CHECK(pixel(im, 8 + 16, 8 + 32 + 16) == expected(1.0));
  // The legend beside the map holds all three colours, and light digits.
  std::set<std::array<int, 3>> legend;
  for (int y = 0; y < im.height(); ++y)
    for (int x = 8 + 96 + 4; x < im.width(); ++x) legend.insert(pixel(im, x, y));
  for (double t : {0.0, 0.5, 1.0}) CHECK(legend.count(expected(t)) == 1);
  CHECK(legend.count({225, 225, 225}) == 1);
}

TEST_CASE("disparity picture: long ranges get a bar, constant maps a single colour, raw keeps K") {
  lf::DisparityMap k(4, 40);
  for (size_t q = 0; q < k.k.size(); ++q) k.k[q] = int(q % 40);
  CHECK(lf::disparity_picture(k).width() > 480);
  const lf::DisparityMap flat(3, 3, 0);
  const lf::Image im = lf::disparity_picture(flat);
  CHECK(pixel(im, 20, 20) == expected(0.5));
  const lf::Image raw = lf::disparity_raw_image(k);
  CHECK(raw.bits() == 16);
  CHECK(raw.width() == 40);
  CHECK(raw.data16()[45] == 5);
}
