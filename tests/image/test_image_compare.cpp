// The screenshot tests' tolerance model: threshold, share over it, ceiling.
#include <doctest/doctest.h>

#include "lfview/image/image_compare.hpp"

namespace {

lf::Image flat(int w, int h, int value) {
  lf::Image im(w, h, 3, 8);
  for (size_t i = 0; i < im.sample_count(); ++i) im.data8()[i] = uint8_t(value);
  return im;
}

}  // namespace

TEST_CASE("compare_images: identical images pass with no pixel over") {
  const lf::Image a = flat(50, 40, 100);
  const lf::CompareResult r = lf::compare_images(a, a);
  CHECK(r.same_shape);
  CHECK(r.pass);
  CHECK(r.pixels_over == 0);
  CHECK(r.worst_difference == 0);
}

TEST_CASE("compare_images: one 8-bit step everywhere is within the threshold") {
  const lf::CompareResult r = lf::compare_images(flat(50, 40, 101), flat(50, 40, 100));
  CHECK(r.pass);
  CHECK(r.pixels_over == 0);
  CHECK(r.worst_difference == doctest::Approx(1));
}

TEST_CASE("compare_images: a few pixels over the threshold pass, more fail") {
  lf::Image a = flat(100, 100, 100);
  const lf::Image ref = flat(100, 100, 100);
  a.data8()[0] = 102;  // 1 of 10000 pixels, 2 steps: 0.01% <= 0.02%
  CHECK(lf::compare_images(a, ref).pass);
  for (int i = 0; i < 3; ++i) a.data8()[3 * (10 + i)] = 102;  // 4 pixels: 0.04%
  const lf::CompareResult r = lf::compare_images(a, ref);
  CHECK_FALSE(r.pass);
  CHECK(r.pixels_over == 4);
}

TEST_CASE("compare_images: one sample over the ceiling fails and is reported") {
  lf::Image a = flat(100, 100, 100);
  a.set(7, 9, 2, 110 / 255.0);
  const lf::CompareResult r = lf::compare_images(a, flat(100, 100, 100));
  CHECK_FALSE(r.pass);
  CHECK(r.worst_x == 7);
  CHECK(r.worst_y == 9);
  CHECK(r.worst_channel == 2);
  CHECK(r.worst_actual == doctest::Approx(110));
  CHECK(r.worst_reference == doctest::Approx(100));
  CHECK(r.summary().find("(7, 9) channel 2: actual 110, reference 100") != std::string::npos);
}

TEST_CASE("compare_images: different sizes never pass") {
  const lf::CompareResult r = lf::compare_images(flat(10, 10, 0), flat(10, 11, 0));
  CHECK_FALSE(r.same_shape);
  CHECK_FALSE(r.pass);
}

TEST_CASE("difference_image marks pixels over the threshold in red") {
  lf::Image a = flat(4, 4, 100);
  a.set(1, 2, 0, 200 / 255.0);
  const lf::Image d = lf::difference_image(a, flat(4, 4, 100));
  CHECK(d.get(1, 2, 0) > 0.5);
  CHECK(d.get(1, 2, 1) == 0);
  CHECK(d.get(0, 0, 0) == doctest::Approx(25 / 255.0).epsilon(0.02));
}
