// SSPB's numerical limits (spec section 4): no NaN/Inf for sigma 1e-6..1e6,
// sigma -> 0 gives SSP, sigma -> inf the plain mean, W == P gives SSP exactly.
#include <doctest/doctest.h>

#include <cmath>
#include <random>

#include "lfview/render/reference.hpp"
#include "lfview/render/render.hpp"
#include "lfview/util/error.hpp"
#include "support/light_fields.hpp"

namespace {

bool all_finite(const lf::ImageF& im) {
  for (float v : im.pixels)
    if (!std::isfinite(v)) return false;
  return true;
}

lf::LightField test_field(int bits) {
  std::mt19937 rng(99);
  return lftest::random_light_field(rng, 4, 5, 11, 11, 3, bits);
}

}  // namespace

TEST_CASE("SSPB stays finite for sigma from 1e-6 to 1e6 and beyond") {
  for (int bits : {8, 16}) {
    const lf::LightField lf = test_field(bits);
    for (double s : {1e-300, 1e-12, 1e-6, 1e-3, 0.1, 1.0, 8.0, 1e3, 1e6, 1e12, 1e300}) {
      const lf::SspbParams p{{}, 5, 9, s, s};
      INFO("sigma " << s << " bits " << bits);
      CHECK(all_finite(lf::render_sspb(lf, p)));
      CHECK(all_finite(lf::reference::render_sspb(lf, p)));
      // Anisotropic extremes too.
      const lf::SspbParams q{{}, 5, 9, s, 1.0 / s};
      CHECK(all_finite(lf::render_sspb(lf, q)));
    }
  }
}

TEST_CASE("SSPB tends to SSP as sigma -> 0") {
  const lf::LightField lf = test_field(8);
  const lf::ImageF ssp = lf::render_ssp(lf, {{}, 5});
  for (double s : {1e-6, 1e-3, 0.05}) {
    INFO("sigma " << s);
    CHECK(lf::max_abs_difference(lf::render_sspb(lf, {{}, 5, 9, s, s}), ssp) <= 1e-6);
    CHECK(lf::max_abs_difference(lf::reference::render_sspb(lf, {{}, 5, 9, s, s}), ssp) <= 1e-6);
  }
}

TEST_CASE("SSPB tends to the plain mean of the contributions as sigma -> inf") {
  // Two 5x5 MIs (values 100 and 200), PS 3, WS 5: columns 2 and 3 get one
  // contribution of each, so their plain mean is 150.
  const lf::LightField lf = lftest::light_field_from(
      10, 5, 1, 8, {5, 5, 0, 0}, [](int x, int, int) { return (x < 5 ? 100 : 200) / 255.0; });
  const lf::ImageF out = lf::render_sspb(lf, {{}, 3, 5, 1e6, 1e6});
  CHECK(out.at(2, 1, 0) * 255 == doctest::Approx(150).epsilon(1e-5));
  CHECK(out.at(3, 1, 0) * 255 == doctest::Approx(150).epsilon(1e-5));
  CHECK(out.at(0, 1, 0) * 255 == doctest::Approx(100).epsilon(1e-5));
}

TEST_CASE("SSPB with W == P equals SSP exactly") {
  for (int bits : {8, 16}) {
    const lf::LightField lf = test_field(bits);
    for (int P : {1, 3, 7, 11})
      for (bool flip : {false, true}) {
        INFO("P " << P << " flip " << flip << " bits " << bits);
        const lf::ImageF ssp = lf::render_ssp(lf, {{0, 0, flip}, P});
        CHECK(lf::max_abs_difference(lf::render_sspb(lf, {{0, 0, flip}, P, P, 8, 8}), ssp) == 0.0);
        CHECK(lf::max_abs_difference(lf::reference::render_sspb(lf, {{0, 0, flip}, P, P, 8, 8}),
                                     ssp) <= 1e-7);
      }
  }
}

TEST_CASE("SSPB parameters: even sizes, a window below the patch, bad sigmas are errors") {
  const lf::LightField lf = test_field(8);
  CHECK_THROWS_AS(lf::render_sspb(lf, {{}, 4, 7, 8, 8}), lf::InputError);
  CHECK_THROWS_AS(lf::render_sspb(lf, {{}, 5, 6, 8, 8}), lf::InputError);
  CHECK_THROWS_AS(lf::render_sspb(lf, {{}, 7, 5, 8, 8}), lf::InputError);
  CHECK_THROWS_AS(lf::render_sspb(lf, {{}, 5, 13, 8, 8}),
                  lf::InputError);  // larger than the 11-pixel MI
  CHECK_THROWS_AS(lf::render_sspb(lf, {{}, 5, 9, 0, 8}), lf::InputError);
  CHECK_THROWS_AS(lf::render_sspb(lf, {{}, 5, 9, 8, -1}), lf::InputError);
  CHECK_THROWS_AS(lf::render_sspb(lf, {{}, 5, 9, NAN, 8}), lf::InputError);
  CHECK_THROWS_AS(lf::render_sspb(lf, {{}, 5, 9, INFINITY, 8}), lf::InputError);
  // The default window (eq. 31) is PS x 1.5 rounded down to odd, capped by the MI.
  CHECK(lf::default_window(lf.grid, {}, 5) == 7);
  CHECK(lf::default_window(lf.grid, {}, 9) == 11);
  CHECK(lf::default_window(lf.grid, {}, 11) == 11);
  CHECK(lf::default_window(lf.grid, {3, 0, false}, 5) == 5);  // only 5 fit around row 8
  CHECK(lf::floor_to_odd(25 * 1.16) == 29);  // the 1e-9 tolerance of "rounded down to odd"
}
