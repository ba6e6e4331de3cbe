// Stimuli on screen: the side-by-side layout at a common height, and resizing.
#include <doctest/doctest.h>

#include <cstdlib>

#include "lfview/study/display_image.hpp"

TEST_CASE("pair layout: a common height of 720 px, each image centred in its half") {
  // The thesis's 4:3 renderings at 720 px are 960 px wide: half of 1920.
  const lf::PairLayout L = lf::layout_pair(1920, 1080, 720, 200, 20, 352, 264, 224, 168);
  CHECK(L.height == 720);
  CHECK(L.left.height == 720);
  CHECK(L.left.width == 960);
  CHECK(L.left.x == 0);
  CHECK(L.right.width == 960);
  CHECK(L.right.x == 960);
  CHECK(L.left.y == (1080 - 200 - 720) / 2);
  CHECK(L.right.y == L.left.y);
}

TEST_CASE("pair layout: smaller screens get a smaller common height, aspect kept") {
  lf::PairLayout L = lf::layout_pair(1280, 800, 720, 200, 20, 400, 300, 400, 300);
  CHECK(L.height == 480);  // the halves' width limits: 640 * 3 / 4
  CHECK(L.left.width == 640);
  CHECK(L.right.x == 640);
  L = lf::layout_pair(1280, 600, 720, 200, 20, 400, 300, 400, 300);
  CHECK(L.height == 360);  // the height limits: 600 - 200 - 2 * 20
  CHECK(L.left.x == (640 - 480) / 2);
  // Different aspect ratios: the wider one limits both heights.
  L = lf::layout_pair(1920, 1080, 720, 200, 20, 400, 100, 400, 300);
  CHECK(L.height == 240);  // 960 * 100 / 400
  CHECK(L.left.width == 960);
  CHECK(L.right.width == 320);
  CHECK(L.right.x == 960 + (960 - 320) / 2);
  // Smaller images than the halves: equal space left and right of each.
  L = lf::layout_pair(1000, 900, 400, 100, 10, 100, 100, 100, 100);
  CHECK(L.height == 400);
  CHECK(L.left.x == 50);
  CHECK(L.right.x == 550);
}

TEST_CASE("display images: any format to RGBA8, resizing keeps flat colours") {
  lf::Image gray16(3, 2, 1, 16);
  for (int i = 0; i < 6; ++i) gray16.data16()[i] = uint16_t(i * 13107);
  const lf::Image rgba = lf::to_rgba8(gray16);
  CHECK(rgba.channels() == 4);
  CHECK(int(rgba.data8()[4 * 5 + 0]) == 255);
  CHECK(int(rgba.data8()[4 * 1 + 2]) == 51);
  CHECK(int(rgba.data8()[4 * 1 + 3]) == 255);

  lf::Image flat(8, 6, 3, 8);
  for (size_t i = 0; i < flat.sample_count(); ++i) flat.data8()[i] = uint8_t(i % 3 == 0 ? 200 : 40);
  const lf::Image big = lf::resize_rgba8(lf::to_rgba8(flat), 40, 30);
  CHECK(big.width() == 40);
  for (int i = 0; i < 40 * 30; ++i) {
    CHECK(std::abs(int(big.data8()[i * 4]) - 200) <= 1);
    CHECK(std::abs(int(big.data8()[i * 4 + 1]) - 40) <= 1);
  }
}
