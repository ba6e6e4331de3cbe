// The colour-mapped picture of a disparity map and its legend.
#include <doctest/doctest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <set>

#include "lfview/render/disparity_io.hpp"
#include "lfview/util/font_file.hpp"
#include "render/legend_text.hpp"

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
  // Light digits (anti-aliased: near the ink colour 225 where the glyphs cover whole pixels).
  CHECK(std::any_of(legend.begin(), legend.end(), [](const std::array<int, 3>& p) {
    return p[0] > 200 && p[0] == p[1] && p[1] == p[2];
  }));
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

TEST_CASE("legend text: DejaVu Sans through stb_truetype, anti-aliased, as wide as measured") {
  // The font the kiosk uses too, from one lookup (fonts-dejavu-core).
  REQUIRE_MESSAGE(!lf::dejavu_sans_path().empty(), "install fonts-dejavu-core");
  lf::Image im(60, 20, 3, 8);
  lf::detail::fill_rect(im, 0, 0, 60, 20, {0, 0, 0});
  lf::detail::draw_text(im, 2, 2, "K=10", 14, {200, 100, 50});
  int min_x = im.width(), max_x = -1, darkest = 255, brightest = 0, partial = 0;
  for (int y = 0; y < im.height(); ++y)
    for (int x = 0; x < im.width(); ++x) {
      const auto p = pixel(im, x, y);
      if (p[0] == 0) continue;
      min_x = std::min(min_x, x), max_x = std::max(max_x, x);
      // Every blend keeps the ink's hue: only the coverage varies.
      CHECK(std::abs(p[1] * 2 - p[0]) <= 2);
      darkest = std::min(darkest, p[0]), brightest = std::max(brightest, p[0]);
      partial += p[0] < 190;
    }
  CHECK(brightest >= 190);  // the stems are (nearly) fully covered ...
  CHECK(darkest < 100);     // ... and the edges are blended (the 3x5 bitmap font had no grey)
  CHECK(partial > 10);
  CHECK(min_x >= 2);
  CHECK(max_x < 2 + lf::detail::text_width("K=10", 14) + 1);
  CHECK(lf::detail::text_width("K=10", 14) > lf::detail::text_width("10", 14));
  CHECK(lf::detail::text_width("", 14) == 0);
}
