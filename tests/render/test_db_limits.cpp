// DB's numerical limits (spec section 4, which DB shares with SSPB): no NaN or
// Inf for any sigma from 1e-300 to 1e300, in the fast and the reference
// implementation; sigma -> 0 tends to the contribution nearest its own
// window centre, sigma -> inf to the plain mean (issue 16, finding 6: DB gave
// NaN for sigma below about 1e-154).
#include <doctest/doctest.h>

#include <cmath>
#include <random>

#include "lfview/render/all_in_focus.hpp"
#include "lfview/render/reference.hpp"
#include "support/scenes.hpp"

namespace {

constexpr double kSigmas[] = {1e-300, 1e-160, 1e-154, 1e-12, 1e-6, 1e-3,  0.1,
                              1.0,    8.0,    1e3,    1e6,   1e12, 1e160, 1e300};

bool all_finite(const lf::ImageF& im) {
  for (float v : im.pixels)
    if (!std::isfinite(v)) return false;
  return true;
}

}  // namespace

TEST_CASE("DB stays finite for sigma from 1e-300 to 1e300, fast and reference alike") {
  const lf::LightField lf = lftest::random_scene(4, 5, 15, 3, 8, 7);
  const lf::DisparityMap k = lftest::random_map(4, 5, 6, 11);
  for (double s : kSigmas) {
    INFO("sigma " << s);
    for (const lf::DbParams& p : {lf::DbParams{{}, 2.0, s, s}, lf::DbParams{{}, 2.0, s, 1.0 / s}}) {
      const lf::ImageF fast = lf::render_db(lf, k, p), ref = lf::reference::render_db(lf, k, p);
      CHECK(all_finite(fast));
      CHECK(all_finite(ref));
      CHECK(lf::max_abs_difference(fast, ref) <= 0.5 / 255);
    }
  }
}

TEST_CASE("DB with a constant odd map equals SSPB at every sigma, the limits included") {
  // SSPB's own limits (sigma -> 0 gives SSP, -> inf the plain mean) are
  // checked in test_sspb_limits.cpp; DB must follow them all the way.
  const lf::LightField lf = lftest::random_scene(4, 5, 15, 3, 8, 4);
  const int P = 5, W = lf::floor_to_odd(P * 1.5);
  const lf::DisparityMap k(4, 5, P);
  for (double s : kSigmas) {
    INFO("sigma " << s);
    const lf::ImageF sspb = lf::reference::render_sspb(lf, lf::SspbParams{{}, P, W, s, s});
    CHECK(lf::max_abs_difference(lf::render_db(lf, k, {{}, 1.5, s, s}), sspb) <= 1e-5);
    CHECK(lf::max_abs_difference(lf::reference::render_db(lf, k, {{}, 1.5, s, s}), sspb) <= 1e-6);
  }
}

TEST_CASE("DB tends to DM as sigma -> 0 and to the plain mean as sigma -> inf") {
  // Every MI uniform (its own value), so each resized window is that value:
  // the nearest contribution of every output pixel is its own MI's (DM), and
  // with equal weights a pixel is the plain mean of the MIs reaching it.
  const int rows = 3, cols = 4;
  const lf::LightField lf = lftest::scene_from(
      rows, cols, 15, 1, 8, [](int i, int j, int, int, int) { return 20 + 60 * i + 15 * j; });
  lf::DisparityMap k = lftest::random_map(rows, cols, 3, 5);
  for (int& v : k.k) v = 2 * v + 1;  // odd: DB's cell size (max odd P) is then DM's (max P)
  const lf::ImageF dm = lf::reference::render_dm(lf, k, {});
  for (double s : {1e-300, 1e-160, 1e-6, 0.05}) {
    INFO("sigma " << s);
    CHECK(lf::max_abs_difference(lf::render_db(lf, k, {{}, 2.0, s, s}), dm) <= 1e-6);
    CHECK(lf::max_abs_difference(lf::reference::render_db(lf, k, {{}, 2.0, s, s}), dm) <= 1e-6);
  }
  // sigma -> inf: the same equal-weight mean at 1e6 and 1e300 (and finite).
  const lf::ImageF wide = lf::reference::render_db(lf, k, {{}, 2.0, 1e6, 1e6});
  for (double s : {1e12, 1e300}) {
    INFO("sigma " << s);
    CHECK(lf::max_abs_difference(lf::render_db(lf, k, {{}, 2.0, s, s}), wide) <= 1e-5);
    CHECK(lf::max_abs_difference(lf::reference::render_db(lf, k, {{}, 2.0, s, s}), wide) <= 1e-6);
  }
  // ... which differs from DM where windows of neighbours overlap.
  CHECK(lf::max_abs_difference(wide, dm) > 10.0 / 255);
}
