// PSNR, SSIM, the interior crop, the bilinear resize and patch-size accuracy.
#include <doctest/doctest.h>

#include <cmath>
#include <random>

#include "lfview/image/measures.hpp"
#include "lfview/util/error.hpp"

namespace {

lf::ImageF random_image(int w, int h, int c, unsigned seed) {
  lf::ImageF im(w, h, c);
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> u(0.f, 1.f);
  for (float& v : im.pixels) v = u(rng);
  return im;
}

}  // namespace

TEST_CASE("measures: PSNR of a known error, identical images and NaN") {
  lf::ImageF a(20, 10, 3), b(20, 10, 3);
  for (float& v : a.pixels) v = 0.5f;
  for (float& v : b.pixels) v = 0.6f;
  CHECK(lf::psnr(a, b) == doctest::Approx(20.0).epsilon(1e-5));
  CHECK(lf::psnr(a, a) == lf::kPsnrCap);
  b.pixels[7] = NAN;
  CHECK(std::isnan(lf::psnr(a, b)));
  CHECK_THROWS_AS(lf::psnr(a, lf::ImageF(20, 11, 3)), lf::InputError);
}

TEST_CASE("measures: the alpha channel is not compared") {
  lf::ImageF a(8, 8, 4), b(8, 8, 4);
  for (size_t k = 3; k < b.pixels.size(); k += 4) b.pixels[k] = 1.f;
  CHECK(lf::psnr(a, b) == lf::kPsnrCap);
  CHECK(lf::ssim(a, b) == doctest::Approx(1.0));
}

TEST_CASE("measures: SSIM is 1 for identical images, symmetric, and falls with noise") {
  const lf::ImageF a = random_image(40, 30, 3, 1);
  CHECK(lf::ssim(a, a) == doctest::Approx(1.0));
  lf::ImageF b = a, c = a;
  std::mt19937 rng(2);
  std::normal_distribution<float> n(0.f, 0.05f);
  for (float& v : b.pixels) v += n(rng);
  for (float& v : c.pixels) v += 4 * n(rng);
  const double sb = lf::ssim(a, b), sc = lf::ssim(a, c);
  CHECK(sb < 0.99);
  CHECK(sc < sb);
  CHECK(lf::ssim(b, a) == doctest::Approx(sb));
  lf::ImageF inv = a;
  for (float& v : inv.pixels) v = 1 - v;
  CHECK(lf::ssim(a, inv) < 0);
  CHECK(lf::ssim(random_image(5, 3, 1, 3), random_image(5, 3, 1, 3)) ==
        doctest::Approx(1.0));  // tiny images
}

TEST_CASE("measures: interior drops a margin on every side") {
  lf::ImageF a(10, 8, 1);
  a.at(2, 2, 0) = 0.25f;
  const lf::ImageF in = lf::interior(a, 2);
  CHECK(in.width == 6);
  CHECK(in.height == 4);
  CHECK(in.at(0, 0, 0) == 0.25f);
  CHECK_THROWS_AS(lf::interior(a, 4), lf::InputError);
}

TEST_CASE("measures: bilinear resize with pixel-centre alignment") {
  const lf::ImageF a = random_image(7, 5, 2, 4);
  CHECK(lf::max_abs_difference(lf::resize_bilinear(a, 7, 5), a) == 0);
  lf::ImageF ramp(2, 1, 1);
  ramp.at(0, 0, 0) = 0.f, ramp.at(1, 0, 0) = 1.f;
  const lf::ImageF up = lf::resize_bilinear(ramp, 4, 1);  // sources -0.25, 0.25, 0.75, 1.25
  CHECK(up.at(0, 0, 0) == doctest::Approx(0.0));
  CHECK(up.at(1, 0, 0) == doctest::Approx(0.25));
  CHECK(up.at(2, 0, 0) == doctest::Approx(0.75));
  CHECK(up.at(3, 0, 0) == doctest::Approx(1.0));
  CHECK_THROWS_AS(lf::resize_bilinear(a, 0, 3), lf::InputError);
}

TEST_CASE("measures: patch-size accuracy over textured MIs and all") {
  const auto a = lf::patch_size_accuracy({7, 7, 9, 3}, {7, 8, 9, 7}, {1, 1, 0, 0});
  CHECK(a.textured == 2);
  CHECK(a.total == 4);
  CHECK(a.exact_textured == doctest::Approx(0.5));
  CHECK(a.mae_textured == doctest::Approx(0.5));
  CHECK(a.exact_all == doctest::Approx(0.5));
  CHECK(a.mae_all == doctest::Approx(5.0 / 4));
  CHECK(std::isnan(lf::patch_size_accuracy({1}, {1}, {0}).exact_textured));
  CHECK_THROWS_AS(lf::patch_size_accuracy({1, 2}, {1}, {0}), lf::InputError);
}
