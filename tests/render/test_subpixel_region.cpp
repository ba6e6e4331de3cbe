// Sub-pixel DM and DB and --region (docs/subpixel-rendering.md): fast
// against reference, the limit where sub-pixel equals the spec, a region
// byte-equal to its part of the whole rendering, and the errors.
#include <doctest/doctest.h>

#include <random>

#include "lfview/render/algorithms.hpp"
#include "lfview/render/all_in_focus.hpp"
#include "lfview/render/reference.hpp"
#include "lfview/synth/synth.hpp"
#include "lfview/util/error.hpp"
#include "support/input_error.hpp"
#include "support/scenes.hpp"
#include "support/simd.hpp"

namespace {

using lftest::kHalfStep;
using lftest::view;

// A random integer map and a sub-pixel map within half a pixel of it.
lf::DisparityMap random_subpixel_map(int rows, int cols, int kmax, uint32_t seed) {
  lf::DisparityMap k = lftest::random_map(rows, cols, kmax, seed);
  std::mt19937 rng(seed + 1);
  std::uniform_real_distribution<double> off(-0.5, 0.5);
  for (int K : k.k) k.subpixel.push_back(std::max(0.0, K + off(rng)));
  return k;
}

// The cells of `region` cut out of a whole rendering.
lf::ImageF cut(const lf::ImageF& whole, const lf::CellRegion& r, int M) {
  lf::ImageF out(r.cols * M, r.rows * M, whole.channels);
  for (int y = 0; y < out.height; ++y)
    for (int x = 0; x < out.width; ++x)
      for (int ch = 0; ch < whole.channels; ++ch)
        out.at(x, y, ch) = whole.at(r.col * M + x, r.row * M + y, ch);
  return out;
}

using lftest::error_of;

}  // namespace

TEST_CASE("sub-pixel DM and DB: fast within half an 8-bit step of the reference") {
  lftest::for_each_simd_target([] {
    uint32_t seed = 40;
    for (int channels : {3, 1, 4})
      for (bool flip : {false, true}) {
        CAPTURE(channels);
        CAPTURE(flip);
        const lf::LightField lf = lftest::random_scene(4, 6, 13, channels, 8, seed++);
        const lf::ViewParams v = view(1, -1, flip);
        const lf::DisparityMap k =
            random_subpixel_map(4, 6, lf::largest_odd_block(lf.grid, v) - 2, seed++);
        lf::DmParams dm{v};
        dm.subpixel = true;
        CHECK(lf::max_abs_difference(lf::render_dm(lf, k, dm),
                                     lf::reference::render_dm(lf, k, dm)) <= kHalfStep);
        for (double wsp : {1.0, 2.0, 3.7}) {
          CAPTURE(wsp);
          lf::DbParams db{v, wsp, 2.0, 3.0};
          db.subpixel = true;
          CHECK(lf::max_abs_difference(lf::render_db(lf, k, db),
                                       lf::reference::render_db(lf, k, db)) <= kHalfStep);
        }
      }
  });
}

TEST_CASE("sub-pixel DM of a constant odd map whose Ks are whole is the spec's DM") {
  const lf::LightField lf = lftest::random_scene(4, 5, 15, 3, 8, 5);
  for (bool flip : {false, true})
    for (int P : {1, 5, 7}) {
      lf::DisparityMap k(4, 5, P);
      k.subpixel.assign(20, double(P));
      lf::DmParams integer{view(1, 0, flip)}, sub = integer;
      sub.subpixel = true;
      CHECK(lf::max_abs_difference(lf::render_dm(lf, k, sub), lf::render_dm(lf, k, integer)) <=
            1e-6);
      CHECK(lf::max_abs_difference(lf::reference::render_dm(lf, k, sub),
                                   lf::reference::render_dm(lf, k, integer)) <= 1e-6);
    }
}

TEST_CASE("sub-pixel patches change the picture where Ks is fractional, not its size") {
  const lf::LightField lf = lftest::random_scene(3, 4, 15, 3, 8, 6);
  lf::DisparityMap k(3, 4, 5);
  k.subpixel.assign(12, 5.4);
  lf::DmParams sub{};
  sub.subpixel = true;
  const lf::ImageF a = lf::render_dm(lf, k, {}), b = lf::render_dm(lf, k, sub);
  CHECK(a.width == b.width);
  CHECK(a.height == b.height);
  CHECK(lf::max_abs_difference(a, b) > 0.01);
}

TEST_CASE("sub-pixel DM and DB need a map with sub-pixel K: a one-line error naming --subpixel") {
  const lf::LightField lf = lftest::random_scene(3, 4, 11, 3, 8, 7);
  const lf::DisparityMap k(3, 4, 3);  // whole K only, as the thesis's map or a --kmap file
  lf::DmParams dm{};
  dm.subpixel = true;
  lf::DbParams db{};
  db.subpixel = true;
  for (const std::string& e :
       {error_of([&] { lf::render_dm(lf, k, dm); }), error_of([&] { lf::render_db(lf, k, db); }),
        error_of([&] { lf::reference::render_dm(lf, k, dm); })}) {
    CHECK(e.find("--subpixel on needs a map with sub-pixel patch sizes") == 0);
    CHECK(e.find("--method robust") != std::string::npos);
  }
}

TEST_CASE("a region of DM and DB is byte-equal to its part of the whole rendering") {
  // The presets' robust maps, integer and sub-pixel, flipped or not; regions
  // at the corners, in the middle and the whole grid.
  lf::synth::Scene s = lf::synth::make_preset("portrait", {37, 7, 9});
  const lf::synth::SynthResult r = lf::synth::generate(s);
  lf::RenderSettings base;
  base.method = lf::DisparityMethod::Robust;
  const lf::CellRegion regions[] = {{0, 0, 2, 3}, {3, 4, 2, 2}, {5, 6, 2, 3}, {0, 0, 7, 9}};
  lftest::for_each_simd_target([&] {
    for (lf::Algorithm a : {lf::Algorithm::DM, lf::Algorithm::DB})
      for (bool subpixel : {false, true})
        for (bool flip : {false, true}) {
          CAPTURE(lf::algorithm_name(a));
          CAPTURE(subpixel);
          CAPTURE(flip);
          lf::LightField lf = r.lf;
          lf.flip = flip;
          lf::RenderSettings whole = base;
          whole.algorithm = a;
          whole.subpixel = subpixel;
          const lf::ImageF all = lf::render(lf, whole);
          const int M = all.width / 9;
          for (const lf::CellRegion& region : regions) {
            CAPTURE(region.row);
            CAPTURE(region.col);
            lf::RenderSettings part = whole;
            part.region = region;
            const lf::ImageF fast = lf::render(lf, part);
            CHECK(fast.pixels == cut(all, region, M).pixels);  // byte-equal
            CHECK(lf::max_abs_difference(
                      fast, lf::render(lf, part, lf::Implementation::Reference)) <= kHalfStep);
          }
        }
  });
}

TEST_CASE("a region outside the grid is a one-line error naming --region and the grid") {
  const lf::LightField lf = lftest::random_scene(3, 4, 11, 3, 8, 9);
  const lf::DisparityMap k(3, 4, 3);
  for (const lf::CellRegion& bad : {lf::CellRegion{2, 0, 2, 1}, lf::CellRegion{0, 3, 1, 2},
                                    lf::CellRegion{-1, 0, 1, 1}, lf::CellRegion{0, 0, 1, 0}}) {
    lf::DmParams dm{};
    dm.region = bad;
    const std::string e = error_of([&] { lf::render_dm(lf, k, dm); });
    CHECK(e.find("--region ") == 0);
    CHECK(e.find("3x4 grid") != std::string::npos);
  }
}
