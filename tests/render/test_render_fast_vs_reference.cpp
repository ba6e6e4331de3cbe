// Every fast texture renderer against its double-precision reference on many
// random light fields: MI sizes 1..40 (non-square too), fractional pitches,
// 1/3/4 channels, 8/16 bit, PoV, flip, PS/WS/sigma; each SIMD target this
// machine runs, forced one at a time.
#include <doctest/doctest.h>

#include <algorithm>
#include <random>

#include "lfview/render/reference.hpp"
#include "lfview/render/render.hpp"
#include "lfview/synth/demo.hpp"
#include "support/light_fields.hpp"
#include "support/scenes.hpp"
#include "support/simd.hpp"

namespace {

using lftest::kHalfStep;

struct Case {
  lf::LightField lf;
  std::string description;
};

Case random_case(std::mt19937& rng, int k) {
  static const int kChannels[] = {1, 3, 4};
  const int channels = kChannels[lftest::uniform(rng, 0, 2)];
  const int bits = lftest::uniform(rng, 0, 1) ? 16 : 8;
  if (k % 4 == 3) {
    lf::LightField lf = lftest::random_light_field_fractional(rng, channels, bits);
    return {std::move(lf), "fractional"};
  }
  const int mi_w = lftest::uniform(rng, 1, 40), mi_h = k % 3 ? mi_w : lftest::uniform(rng, 1, 40);
  const int big = std::max(mi_w, mi_h);
  const int rows = lftest::uniform(rng, 1, big > 20 ? 3 : 6),
            cols = lftest::uniform(rng, 1, big > 20 ? 3 : 6);
  return {lftest::random_light_field(rng, rows, cols, mi_w, mi_h, channels, bits), "integer"};
}

// A random PoV at which a block of n fits (n <= min(w, h)).
lf::ViewParams random_view(std::mt19937& rng, const lf::LensletGrid& g, int n) {
  lf::ViewParams v;
  v.pov_row =
      lftest::uniform(rng, n / 2 - g.center_row(), g.mi_height() - n + n / 2 - g.center_row());
  v.pov_col =
      lftest::uniform(rng, n / 2 - g.center_col(), g.mi_width() - n + n / 2 - g.center_col());
  v.flip = lftest::uniform(rng, 0, 1);
  return v;
}

std::string describe(const Case& c, const char* algo, const lf::ViewParams& v, int p, int w = 0) {
  const auto& g = c.lf.grid;
  return std::string(algo) + " " + c.description + " pitch " + std::to_string(g.spec().pitch_x) +
         "x" + std::to_string(g.spec().pitch_y) + " grid " + std::to_string(g.rows()) + "x" +
         std::to_string(g.cols()) + " ch " + std::to_string(c.lf.image.channels()) + " bits " +
         std::to_string(c.lf.image.bits()) + " pov " + std::to_string(v.pov_row) + "," +
         std::to_string(v.pov_col) + (v.flip ? " flip" : "") + " P " + std::to_string(p) + " W " +
         std::to_string(w);
}

}  // namespace

TEST_CASE("AV and SSP fast paths equal their references on random light fields") {
  lftest::for_each_simd_target([] {
    std::mt19937 rng(20261214);
    for (int k = 0; k < 120; ++k) {
      const Case c = random_case(rng, k);
      const auto& g = c.lf.grid;
      const lf::ViewParams v1 = random_view(rng, g, 1);
      const lf::AvParams av{v1};
      INFO(describe(c, "AV", v1, 1));
      CHECK(lf::max_abs_difference(lf::render_av(c.lf, av), lf::reference::render_av(c.lf, av)) <=
            1e-6);

      const int P = lftest::uniform(rng, 1, std::min(g.mi_width(), g.mi_height()));
      const lf::ViewParams vp = random_view(rng, g, P);
      const lf::SspParams ssp{vp, P};
      INFO(describe(c, "SSP", vp, P));
      CHECK(lf::max_abs_difference(lf::render_ssp(c.lf, ssp),
                                   lf::reference::render_ssp(c.lf, ssp)) <= 1e-6);
    }
  });
}

TEST_CASE("SSPB fast path is within half an 8-bit step of its reference on random light fields") {
  lftest::for_each_simd_target([] {
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> log_sigma(-1.5, 2.5);
    for (int k = 0; k < 120; ++k) {
      const Case c = random_case(rng, k);
      const auto& g = c.lf.grid;
      const int n = std::min(g.mi_width(), g.mi_height());
      const int largest_odd = n % 2 ? n : n - 1;
      const int P = 2 * lftest::uniform(rng, 0, (largest_odd - 1) / 2) + 1;
      const int W = 2 * lftest::uniform(rng, (P - 1) / 2, (largest_odd - 1) / 2) + 1;
      const lf::ViewParams v = random_view(rng, g, W);
      lf::SspbParams p{v, P, k % 5 == 0 ? 0 : W, std::pow(10.0, log_sigma(rng)),
                       std::pow(10.0, log_sigma(rng))};
      if (p.window == 0 && lf::default_window(g, v, P) < P) p.window = W;
      INFO(describe(c, "SSPB", v, P, p.window) << " sigma " << p.sigma_x << "," << p.sigma_y);
      const lf::ImageF fast = lf::render_sspb(c.lf, p), ref = lf::reference::render_sspb(c.lf, p);
      CHECK(lf::max_abs_difference(fast, ref) <= kHalfStep);
    }
  });
}

TEST_CASE("SSPB on long rows and columns of MIs, windows many patches wide, equals its reference") {
  // Enough MIs along an axis that windows near the borders and windows in
  // the interior (which share their weights) both occur, with windows
  // reaching up to seven cells: the random grids above are too small.
  lftest::for_each_simd_target([] {
    std::mt19937 rng(20261225);
    for (int k = 0; k < 16; ++k) {
      const int mi = lftest::uniform(rng, 9, 15), along = lftest::uniform(rng, 16, 24);
      const int rows = k % 2 ? along : 2, cols = k % 2 ? 2 : along;
      const lf::LightField lf =
          lftest::random_light_field(rng, rows, cols, mi, mi, k % 3 ? 3 : 1, k % 4 ? 8 : 16);
      const int largest_odd = mi % 2 ? mi : mi - 1;
      const int P = 2 * lftest::uniform(rng, 0, 2) + 1;
      const int W = 2 * lftest::uniform(rng, (largest_odd - 1) / 4, (largest_odd - 1) / 2) + 1;
      const lf::ViewParams v = random_view(rng, lf.grid, W);
      const double sigma = lftest::uniform(rng, 1, 4);
      const lf::SspbParams p{v, P, W, sigma, sigma};
      INFO("grid " << rows << "x" << cols << " MI " << mi << " P " << P << " W " << W
                   << (v.flip ? " flip" : ""));
      CHECK(lf::max_abs_difference(lf::render_sspb(lf, p), lf::reference::render_sspb(lf, p)) <=
            kHalfStep);
    }
  });
}

TEST_CASE("SSPB on the demo light field matches its reference (default window, sigma 8)") {
  const lf::LightField demo = lf::make_demo_light_field({15, 6, 8});
  for (int P : {3, 5, 7}) {
    const lf::SspbParams p{{}, P, 0, 8, 8};
    CHECK(lf::max_abs_difference(lf::render_sspb(demo, p), lf::reference::render_sspb(demo, p)) <=
          kHalfStep);
  }
}
