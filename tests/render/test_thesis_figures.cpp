// The thesis's schematic examples (chapter 3.2, figures 18-30) as tests.
#include <doctest/doctest.h>

#include <cmath>

#include "lfview/render/reference.hpp"
#include "lfview/render/render.hpp"
#include "support/light_fields.hpp"

namespace {

// Figure 18: 2 x 3 MIs of 3 x 3 pixels; pixel (r, c) of MI k = i*3 + j holds
// the value k*9 + r*3 + c + 1 (in 8-bit steps), so every pixel is unique.
lf::LightField figure18() {
  return lftest::light_field_from(9, 6, 1, 8, {3, 3, 0, 0}, [](int x, int y, int) {
    const int k = (y / 3) * 3 + x / 3, p = (y % 3) * 3 + x % 3;
    return (k * 9 + p + 1) / 255.0;
  });
}

double fig18_value(int i, int j, int r, int c) {
  return ((i * 3 + j) * 9 + r * 3 + c + 1) / 255.0;
}

}  // namespace

TEST_CASE("figure 18-20: AV renders the 9 perspectives of a 3x3 MI at MLA size") {
  const lf::LightField lf = figure18();
  int perspectives = 0;
  for (int dr = -1; dr <= 1; ++dr)
    for (int dc = -1; dc <= 1; ++dc) {
      const lf::AvParams p{{dr, dc, false}};
      const lf::ImageF fast = lf::render_av(lf, p), ref = lf::reference::render_av(lf, p);
      REQUIRE(fast.width == 3);
      REQUIRE(fast.height == 2);
      for (int i = 0; i < 2; ++i)
        for (int j = 0; j < 3; ++j) {
          CHECK(fast.at(j, i, 0) ==
                doctest::Approx(fig18_value(i, j, 1 + dr, 1 + dc)).epsilon(1e-6));
          CHECK(ref.at(j, i, 0) ==
                doctest::Approx(fig18_value(i, j, 1 + dr, 1 + dc)).epsilon(1e-6));
        }
      ++perspectives;
    }
  CHECK(perspectives == 9);
  CHECK_THROWS(lf::render_av(lf, lf::AvParams{{2, 0, false}}));  // a 10th perspective leaves the MI
}

TEST_CASE("figure 22: SSP with patch size 2 has exactly 4 perspectives of twice the MLA size") {
  const lf::LightField lf = figure18();
  int valid = 0;
  for (int dr = -2; dr <= 2; ++dr)
    for (int dc = -2; dc <= 2; ++dc) {
      const lf::SspParams p{{dr, dc, false}, 2};
      bool ok = true;
      try {
        lf::validate(lf.grid, p);
      } catch (const std::exception&) {
        ok = false;
      }
      if (!ok) continue;
      ++valid;
      const lf::ImageF out = lf::render_ssp(lf, p);
      REQUIRE(out.width == 6);
      REQUIRE(out.height == 4);
      // Block top-left is centre + PoV - P/2 = 1 + d - 1 = d (eq. 6).
      for (int i = 0; i < 2; ++i)
        for (int j = 0; j < 3; ++j)
          for (int u = 0; u < 2; ++u)
            for (int v = 0; v < 2; ++v)
              CHECK(out.at(j * 2 + v, i * 2 + u, 0) ==
                    doctest::Approx(fig18_value(i, j, dr + u, dc + v)).epsilon(1e-6));
      CHECK(lf::max_abs_difference(out, lf::reference::render_ssp(lf, p)) <= 1e-7);
    }
  CHECK(valid == 4);  // eq. 8: (3 - (2 - 1)) x (3 - (2 - 1))
}

TEST_CASE("figures 26-30: two 5x5 MIs, PS 3, WS 5 blend into a 3x6 image") {
  // Figure 26: MI 0 holds 1s, MI 1 holds 2s (here 100 and 200 8-bit steps).
  const lf::LightField lf = lftest::light_field_from(
      10, 5, 1, 8, {5, 5, 0, 0}, [](int x, int, int) { return (x < 5 ? 100 : 200) / 255.0; });
  const lf::SspbParams p{{0, 0, false}, 3, 5, 8.0, 8.0};
  const lf::ImageF fast = lf::render_sspb(lf, p), ref = lf::reference::render_sspb(lf, p);
  REQUIRE(fast.width == 6);  // figure 28: the pixels beyond the output are dropped
  REQUIRE(fast.height == 3);
  // Columns 2 and 3 are where the windows overlap (figure 27): window pixel
  // offsets from the centres are 1 and 2 there; eq. 10-11 give the blend.
  const double g1 = std::exp(-1.0 / 128), g2 = std::exp(-4.0 / 128);
  const double expected[6] = {
      100, 100, (100 * g1 + 200 * g2) / (g1 + g2), (100 * g2 + 200 * g1) / (g1 + g2), 200, 200};
  for (int y = 0; y < 3; ++y)
    for (int x = 0; x < 6; ++x) {
      CHECK(fast.at(x, y, 0) * 255 == doctest::Approx(expected[x]).epsilon(1e-5));
      CHECK(ref.at(x, y, 0) * 255 == doctest::Approx(expected[x]).epsilon(1e-6));
    }
  // Figure 30: smooth transition, monotone from left to right.
  for (int x = 1; x < 6; ++x) CHECK(fast.at(x, 1, 0) >= fast.at(x - 1, 1, 0));
  CHECK(expected[2] < 150);  // nearer its own window centre: mostly MI 0
  CHECK(expected[3] > 150);
}
