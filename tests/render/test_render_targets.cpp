// Rendering straight into 8/16-bit or RGBA8 storage equals quantising the
// float rendering, for every algorithm and SIMD target; the one rounding
// (quantize_scaled) equals std::nearbyint of the clamped value.
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>

#include "image/quantize_samples.hpp"
#include "lfview/render/algorithms.hpp"
#include "lfview/util/simd.hpp"
#include "render/sample_access.hpp"
#include "support/light_fields.hpp"
#include "support/simd.hpp"

namespace {

// The expected RGBA8 of a float rendering: quantised, grey repeated, opaque.
std::vector<uint8_t> expected_rgba(const lf::ImageF& f) {
  const lf::Image q = lf::quantize(f, 8);
  std::vector<uint8_t> out(size_t(f.width) * f.height * 4);
  for (size_t p = 0; p < size_t(f.width) * f.height; ++p) {
    for (int c = 0; c < 3; ++c)
      out[p * 4 + c] = q.data8()[p * f.channels + (f.channels >= 3 ? c : 0)];
    out[p * 4 + 3] = 255;
  }
  return out;
}

bool same_samples(const lf::Image& a, const lf::Image& b) {
  if (a.width() != b.width() || a.height() != b.height() || a.channels() != b.channels() ||
      a.bits() != b.bits())
    return false;
  for (size_t k = 0; k < a.sample_count(); ++k)
    if ((a.bits() == 16 ? a.data16()[k] : a.data8()[k]) !=
        (b.bits() == 16 ? b.data16()[k] : b.data8()[k]))
      return false;
  return true;
}

}  // namespace

TEST_CASE("quantize_scaled rounds like nearbyint of the clamped value, NaN and infinities give 0") {
  const float tie8 = 0.5f / 255.f, tie16 = 2.5f / 65535.f;
  for (float v : {0.f, 1.f, -0.f, -1e-9f, 1.0000001f, 0.5f, tie8, 3 * tie8, tie16, 0.123456f,
                  0.999999f, std::nextafter(tie8, 1.f), std::nextafter(tie8, 0.f)})
    for (float scale : {255.f, 65535.f}) {
      CAPTURE(v);
      CAPTURE(scale);
      CHECK(lf::detail::quantize_scaled(v, scale) ==
            std::nearbyint(std::clamp(v, 0.f, 1.f) * scale));
    }
  std::mt19937 rng(3);
  std::uniform_real_distribution<float> u(-0.1f, 1.1f);
  for (int k = 0; k < 100000; ++k) {
    const float v = u(rng);
    REQUIRE(lf::detail::quantize_scaled(v, 255.f) ==
            std::nearbyint(std::clamp(v, 0.f, 1.f) * 255.f));
  }
  for (float v : {std::numeric_limits<float>::quiet_NaN(), std::numeric_limits<float>::infinity(),
                  -std::numeric_limits<float>::infinity()})
    CHECK(lf::detail::quantize_scaled(v, 255.f) == 0.f);
}

TEST_CASE("every 8- and 16-bit sample rounds back to itself through its float value") {
  // Why SSP may copy samples straight into a target of the input's depth.
  for (int v = 0; v <= 255; ++v)
    REQUIRE(lf::detail::quantize_scaled(float(v) * lf::detail::kUnit<uint8_t>, 255.f) == v);
  for (int v = 0; v <= 65535; ++v)
    REQUIRE(lf::detail::quantize_scaled(float(v) * lf::detail::kUnit<uint16_t>, 65535.f) == v);
}

TEST_CASE("direct 8-bit, 16-bit and RGBA8 outputs equal rounding the float rendering") {
  lftest::for_each_simd_target([] {
    std::mt19937 rng(99);
    for (int k = 0; k < 24; ++k) {
      constexpr int kChannels[] = {1, 3, 4, 2};
      const int channels = kChannels[k % 4], bits = k % 3 ? 8 : 16;
      const int mi = lftest::uniform(rng, 9, 21);
      lf::LightField lf = lftest::random_light_field(rng, 3, 4, mi, mi, channels, bits);
      lf.flip = k % 2;  // the camera's flip (render and render_into both take it from here)
      lf::RenderSettings s;
      s.algorithm = lf::Algorithm(k % 5);
      s.patch = 3;
      s.sigma_x = 2.5;
      s.block = 3;
      auto map = std::make_shared<lf::DisparityMap>(3, 4, 3);
      for (int& v : map->k) v = lftest::uniform(rng, 1, 5);
      s.disparity = map;
      CAPTURE(k);
      CAPTURE(lf::algorithm_name(s.algorithm));
      const lf::ImageF f = lf::render(lf, s);
      for (int out_bits : {8, 16}) {
        CAPTURE(out_bits);
        CHECK(same_samples(lf::render_image(lf, s, out_bits), lf::quantize(f, out_bits)));
      }
      std::vector<uint8_t> rgba(size_t(f.width) * f.height * 4 + 8, 7);  // stride with padding
      const size_t stride = size_t(f.width) * 4;
      lf::render_into(lf, s, lf::rgba8_target(rgba.data(), f.width, f.height, f.channels, stride));
      rgba.resize(size_t(f.width) * f.height * 4);
      CHECK(rgba == expected_rgba(f));
    }
  });
}

TEST_CASE("a render target of the wrong size is refused") {
  std::mt19937 rng(1);
  const lf::LightField lf = lftest::random_light_field(rng, 2, 2, 9, 9, 3, 8);
  lf::ImageF wrong(5, 5, 3);
  CHECK_THROWS_AS(lf::render_ssp(lf, lf::SspParams{{}, 3}, lf::target_of(wrong)),
                  std::invalid_argument);
}
