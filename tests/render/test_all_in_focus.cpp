// DM and DB (spec sections 6-7): fast against reference, the limits where
// they equal SSP and SSPB, edge cases and errors.
#include <doctest/doctest.h>

#include <cmath>
#include <random>

#include "lfview/render/all_in_focus.hpp"
#include "lfview/render/reference.hpp"
#include "lfview/synth/demo.hpp"
#include "lfview/util/error.hpp"
#include "support/scenes.hpp"
#include "support/simd.hpp"

namespace {

using lftest::kHalfStep;
using lftest::view;

bool all_finite(const lf::ImageF& im) {
  for (float v : im.pixels)
    if (!std::isfinite(v)) return false;
  return true;
}

}  // namespace

TEST_CASE("DM with a constant map K = P equals SSP with patch size P") {
  const lf::LightField lf = lftest::random_scene(4, 5, 11, 3, 8, 3);
  for (bool flip : {false, true})
    for (int P : {1, 4, 7}) {
      const lf::DmParams p{view(1, -1, flip)};
      const lf::ImageF ssp = lf::reference::render_ssp(lf, lf::SspParams{p.view, P});
      const lf::DisparityMap k(4, 5, P);
      CHECK(lf::max_abs_difference(lf::render_dm(lf, k, p), ssp) <= 1e-6);
      CHECK(lf::max_abs_difference(lf::reference::render_dm(lf, k, p), ssp) <= 1e-6);
    }
}

TEST_CASE("DB with a constant odd map and a window that fits equals SSPB") {
  const lf::LightField lf = lftest::random_scene(4, 5, 15, 3, 8, 4);
  for (bool flip : {false, true})
    for (int P : {3, 5}) {
      const lf::DbParams p{view(0, 1, flip), 1.5, 2.5, 4.0};
      const int W = lf::floor_to_odd(P * 1.5);
      const lf::ImageF sspb =
          lf::reference::render_sspb(lf, lf::SspbParams{p.view, P, W, 2.5, 4.0});
      const lf::DisparityMap k(4, 5, P);
      CHECK(lf::max_abs_difference(lf::render_db(lf, k, p), sspb) <= 1e-5);
      CHECK(lf::max_abs_difference(lf::reference::render_db(lf, k, p), sspb) <= 1e-6);
    }
}

TEST_CASE("DM and DB: fast within half an 8-bit step of the reference on random maps") {
  // Every target computes the same floats (gather_lerp's table lookups and
  // gathers included): each output is compared with the first target's too.
  std::vector<lf::ImageF> first;
  size_t next = 0;
  auto same_as_first = [&](const lf::ImageF& im) {
    if (next == first.size()) first.push_back(im);
    return lf::max_abs_difference(im, first[next++]) == 0;
  };
  lftest::for_each_simd_target([&] {
    next = 0;
    struct Case {
      int channels, bits;
    };
    uint32_t seed = 10;
    for (Case c : {Case{3, 8}, Case{1, 8}, Case{4, 16}, Case{2, 16}})
      for (bool flip : {false, true}) {
        CAPTURE(c.channels);
        CAPTURE(flip);
        const lf::LightField lf = lftest::random_scene(4, 6, 13, c.channels, c.bits, seed++);
        const lf::ViewParams v = view(1, 2, flip);
        const int fit = lf::largest_odd_block(lf.grid, v);
        const lf::DisparityMap k = lftest::random_map(4, 6, fit - 1, seed++);
        const lf::DmParams dm{v};
        const lf::ImageF dm_fast = lf::render_dm(lf, k, dm);
        CHECK(lf::max_abs_difference(dm_fast, lf::reference::render_dm(lf, k, dm)) <= kHalfStep);
        CHECK(all_finite(dm_fast));
        CHECK(same_as_first(dm_fast));
        for (double wsp : {1.0, 2.0, 3.7})
          for (double sigma : {1e-6, 1.3, 8.0, 1e6}) {
            CAPTURE(wsp);
            CAPTURE(sigma);
            const lf::DbParams db{v, wsp, sigma, sigma * 1.5};
            const lf::ImageF db_fast = lf::render_db(lf, k, db);
            CHECK(lf::max_abs_difference(db_fast, lf::reference::render_db(lf, k, db)) <=
                  kHalfStep);
            CHECK(all_finite(db_fast));
            CHECK(same_as_first(db_fast));
          }
      }
  });
}

TEST_CASE(
    "DM and DB on the demo from its estimated map: fast within half a step of the reference") {
  const lf::LightField lf = lf::make_demo_light_field({37, 6, 8});
  lf::DisparityParams dp;
  dp.block = 7;
  const lf::DisparityMap k = lf::estimate_disparity(lf, dp);
  const lf::DmParams dm{};
  CHECK(lf::max_abs_difference(lf::render_dm(lf, k, dm), lf::reference::render_dm(lf, k, dm)) <=
        kHalfStep);
  const lf::DbParams db{};
  const lf::ImageF ref = lf::reference::render_db(lf, k, db);
  lftest::for_each_simd_target([&] {
    const lf::ImageF fast = lf::render_db(lf, k, db);
    CHECK(fast.width == 8 * 15);  // M = 15, the front layer
    CHECK(lf::max_abs_difference(fast, ref) <= kHalfStep);
  });
}

TEST_CASE("DM and DB: a flat image gives K = 0, patch size 1, and the flat value") {
  const lf::LightField lf = lftest::flat_scene(3, 4, 9, 51);
  lf::DisparityParams dp;
  dp.block = 3;
  const lf::DisparityMap k = lf::estimate_disparity(lf, dp);
  CHECK(k.k == std::vector<int>(12, 0));
  const lf::ImageF dm = lf::render_dm(lf, k, {});
  CHECK(dm.width == 4);
  CHECK(dm.height == 3);
  const lf::ImageF db = lf::render_db(lf, k, {});
  CHECK(db.width == 4);
  for (const lf::ImageF* im : {&dm, &db})
    for (float v : im->pixels) CHECK(v == doctest::Approx(51 / 255.0).epsilon(1e-6));
}

TEST_CASE("DM and DB: a 1x1 grid renders from a given map") {
  const lf::LightField lf = lftest::random_scene(1, 1, 9, 3, 8, 8);
  const lf::DisparityMap k(1, 1, 4);
  const lf::ImageF dm = lf::render_dm(lf, k, {});
  CHECK(dm.width == 4);
  CHECK(lf::max_abs_difference(dm, lf::reference::render_dm(lf, k, {})) <= kHalfStep);
  const lf::ImageF db = lf::render_db(lf, k, {});
  CHECK(db.width == 5);  // odd P
  CHECK(lf::max_abs_difference(db, lf::reference::render_db(lf, k, {})) <= kHalfStep);
}

TEST_CASE("DM and DB: invalid maps and parameters are one-line input errors") {
  const lf::LightField lf = lftest::random_scene(3, 4, 9, 3, 8, 9);
  CHECK_THROWS_AS(lf::render_dm(lf, lf::DisparityMap(3, 3, 1), {}), lf::InputError);  // wrong size
  CHECK_THROWS_AS(lf::render_db(lf, lf::DisparityMap(4, 4, 1), {}), lf::InputError);
  CHECK_THROWS_AS(lf::reference::render_dm(lf, lf::DisparityMap(3, 3, 1), {}), lf::InputError);
  CHECK_THROWS_AS(lf::render_dm(lf, lf::DisparityMap(3, 4, 10), {}),
                  lf::InputError);                                  // leaves the MI
  CHECK_NOTHROW(lf::render_db(lf, lf::DisparityMap(3, 4, 8), {}));  // odd 9 just fits
  CHECK_THROWS_AS(lf::render_db(lf, lf::DisparityMap(3, 4, 10), {}),
                  lf::InputError);  // odd 11 does not
  lf::DisparityMap negative(3, 4, 1);
  negative.at(1, 2) = -1;
  CHECK_THROWS_AS(lf::render_dm(lf, negative, {}), lf::InputError);
  // A PoV offset shrinks what fits: K 7 fits at the centre, not at PoV 0,2.
  CHECK_NOTHROW(lf::render_dm(lf, lf::DisparityMap(3, 4, 7), {}));
  CHECK_THROWS_AS(lf::render_dm(lf, lf::DisparityMap(3, 4, 7), {view(0, 2, false)}),
                  lf::InputError);
  const lf::DisparityMap k(3, 4, 3);
  for (double wsp : {0.5, 0.0, std::nan(""), double(INFINITY), 100.0})
    CHECK_THROWS_AS(lf::render_db(lf, k, lf::DbParams{{}, wsp}), lf::InputError);
  CHECK_THROWS_AS(lf::render_db(lf, k, lf::DbParams{{}, 2.0, 0.0, 8.0}), lf::InputError);
  CHECK_THROWS_AS(lf::render_db(lf, k, lf::DbParams{{}, 2.0, 8.0, -1.0}), lf::InputError);
  try {
    lf::render_dm(lf, lf::DisparityMap(3, 4, 7), {view(0, 2, false)});
  } catch (const lf::InputError& e) {
    const std::string m = e.what();
    CHECK(m.find("micro image (0, 0) has K 7") != std::string::npos);
    CHECK(m.find("--pov 0,2") != std::string::npos);
    CHECK(m.find('\n') == std::string::npos);
  }
}

TEST_CASE("DB layout: odd patches, windows P*WSP rounded down to odd within the MI, S from M") {
  const lf::LensletGrid grid(4 * 15, 15, {15, 15, 0, 0});
  lf::DisparityMap k(1, 4);
  k.k = {0, 4, 5, 9};
  const lf::DbLayout L = lf::db_layout(grid, k, lf::DbParams{{}, 1.6});
  CHECK(L.patch == std::vector<int>{1, 5, 5, 9});
  CHECK(L.window == std::vector<int>{1, 7, 7, 13});  // 9 * 1.6 = 14.4 -> 13
  CHECK(L.M == 9);
  CHECK(L.S == 13);
  const lf::DbLayout wide = lf::db_layout(grid, k, lf::DbParams{{}, 3.0});
  CHECK(wide.window[3] == 15);  // 27 does not fit: the largest odd that does
  CHECK(wide.S == 27);          // the output window is not limited by the MI
}

TEST_CASE("DM and DB: fast within half a step of the reference on a fractional grid") {
  lf::LightField lf = lftest::random_scene(1, 1, 64, 3, 8, 32);
  lf.grid = lf::LensletGrid(64, 64, lf::GridSpec{11.5, 12.25, 0.5, 1.0});
  const lf::DisparityMap k = lftest::random_map(lf.grid.rows(), lf.grid.cols(), 10, 5);
  CHECK(lf::max_abs_difference(lf::render_dm(lf, k, {}), lf::reference::render_dm(lf, k, {})) <=
        kHalfStep);
  CHECK(lf::max_abs_difference(lf::render_db(lf, k, {}), lf::reference::render_db(lf, k, {})) <=
        kHalfStep);
}
