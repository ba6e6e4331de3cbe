// Hexagonal and rotated grids (docs/hexagonal-and-rotated-grids.md): the
// micro-image stack, the output raster's owners, every fast path against its
// double-precision reference on random hexagonal and turned cameras (the
// tolerances of the rectangular tests; each SIMD target the machine runs,
// forced one at a time), and the synthetic ground truth.
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <random>

#include "lfview/image/measures.hpp"
#include "lfview/render/algorithms.hpp"
#include "lfview/render/camera.hpp"
#include "lfview/render/hex_raster.hpp"
#include "lfview/render/mi_stack.hpp"
#include "lfview/render/reference.hpp"
#include "lfview/synth/synth.hpp"
#include "lfview/util/error.hpp"
#include "support/input_error.hpp"
#include "support/light_fields.hpp"
#include "support/simd.hpp"

namespace {

constexpr double kHalfStep = 0.5 / 255;

// A random hexagonal or turned camera over a random image.
struct Case {
  lf::LightField lf;
  std::string description;
};

Case random_case(std::mt19937& rng, int k) {
  std::uniform_real_distribution<double> u(0, 1);
  lf::GridSpec s;
  const bool hex = k % 3 != 2;
  const double d = lftest::uniform(rng, 6, 22) + (k % 2 ? u(rng) : 0);
  if (hex) {
    s.layout = lf::GridLayout::Hexagonal;
    s.stagger = k % 4 < 2 ? lf::Stagger::Rows : lf::Stagger::Columns;
    s.shift_odd = lftest::uniform(rng, 0, 1);
    lf::regular_hex_pitch(s.stagger, d, s.pitch_x, s.pitch_y);
  } else {
    s.pitch_x = d;
    s.pitch_y = d + (k % 5 == 0 ? 1.5 : 0);
  }
  s.rotation = k % 5 == 1 ? 0 : (u(rng) - 0.5) * 10;
  s.origin_x = 8 + 4 * u(rng);
  s.origin_y = 8 + 4 * u(rng);
  static const int kChannels[] = {1, 3, 4};
  const int channels = kChannels[lftest::uniform(rng, 0, 2)], bits = k % 2 ? 16 : 8;
  const int W = int(d * lftest::uniform(rng, 3, 6)) + 30,
            H = int(d * lftest::uniform(rng, 3, 5)) + 30;
  Case c{lftest::light_field_from(W, H, channels, bits, s, [&](int, int, int) { return u(rng); }),
         ""};
  c.lf.flip = lftest::uniform(rng, 0, 1);
  c.description = std::string(hex ? "hexagonal " : "rectangular ") +
                  (s.stagger == lf::Stagger::Rows ? "rows " : "columns ") +
                  (s.shift_odd ? "odd " : "even ") + "D " + std::to_string(d) + " rotation " +
                  std::to_string(s.rotation) + " grid " + std::to_string(c.lf.grid.rows()) + "x" +
                  std::to_string(c.lf.grid.cols()) + (c.lf.flip ? " flip" : "") + " ch " +
                  std::to_string(channels) + " bits " + std::to_string(bits);
  return c;
}

lf::ViewParams random_view(std::mt19937& rng, const lf::LensletGrid& g, int n, bool flip) {
  lf::ViewParams v;
  v.pov_row =
      lftest::uniform(rng, n / 2 - g.center_row(), g.mi_height() - n + n / 2 - g.center_row());
  v.pov_col =
      lftest::uniform(rng, n / 2 - g.center_col(), g.mi_width() - n + n / 2 - g.center_col());
  v.flip = flip;
  return v;
}

}  // namespace

TEST_CASE("hex raster: the owners of docs/hexagonal-and-rotated-grids.md's figure") {
  const lf::HexRaster r(3, 3, std::sqrt(3.0) / 2, 0, 4);
  CHECK(r.width() == 14);
  CHECK(r.height() == 11);
  const char* rows[6] = {"AAAABBBBCCCCCC", "AAAABBBBCCCCCC", "AAAABBBBCCCCCF",
                         "AAADDBBEECCFFF", "AADDDDEEEEFFFF", "DDDDDDEEEEFFFF"};
  for (int y = 0; y < 6; ++y)
    for (int x = 0; x < 14; ++x) {
      const auto [i, j] = r.owner(x, y);
      CAPTURE(x);
      CAPTURE(y);
      CHECK(char('A' + 3 * i + j) == rows[y][x]);
    }
}

TEST_CASE("micro-image stack: whole pixels unrotated, bilinear and rounded when turned") {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(0, 1);
  lf::GridSpec s;
  s.layout = lf::GridLayout::Hexagonal;
  lf::regular_hex_pitch(lf::Stagger::Columns, 11.3, s.pitch_x, s.pitch_y);
  s.stagger = lf::Stagger::Columns;
  s.origin_x = 3;
  s.origin_y = 4;
  lf::LightField lf =
      lftest::light_field_from(90, 70, 3, 8, s, [&](int, int, int) { return u(rng); });
  const lf::LightField st = lf::build_mi_stack(lf);
  const lf::LensletGrid& g = lf.grid;
  CHECK(lf::stack_transposed(g));
  CHECK(st.grid.rows() == g.cols());
  for (int i = 0; i < g.rows(); ++i)
    for (int j = 0; j < g.cols(); ++j)
      for (int r = 0; r < g.mi_height(); ++r)
        for (int c = 0; c < g.mi_width(); ++c)  // transposed: MI (j, i), pixel (c, r)
          CHECK(st.image.get(i * g.mi_height() + r, j * g.mi_width() + c, 1) ==
                lf.image.get(g.mi_left(i, j) + c, g.mi_top(i, j) + r, 1));
  lf.grid = lf::LensletGrid(90, 70, [&] {
    lf::GridSpec t = s;
    t.stagger = lf::Stagger::Rows;
    lf::regular_hex_pitch(lf::Stagger::Rows, 11.3, t.pitch_x, t.pitch_y);
    t.rotation = 3;
    return t;
  }());
  const lf::LightField turned = lf::build_mi_stack(lf);
  const double th = 3 * M_PI / 180;
  const lf::LensletGrid& h = lf.grid;
  const int w = h.mi_width();
  for (int i = 0; i < h.rows(); ++i)
    for (int j = 0; j < h.cols(); ++j) {
      const int r = 2, c = 9;  // any MI pixel
      const double dx = c - h.center_col(), dy = r - h.center_row();
      const double x = h.mi_left(i, j) + h.center_col() + std::cos(th) * dx - std::sin(th) * dy;
      const double y = h.mi_top(i, j) + h.center_row() + std::sin(th) * dx + std::cos(th) * dy;
      const int x0 = int(std::floor(x)), y0 = int(std::floor(y));
      const double tx = x - x0, ty = y - y0;
      auto at = [&](int a, int b) { return lf.image.get(a, b, 0) * 255; };
      const double v = (1 - ty) * ((1 - tx) * at(x0, y0) + tx * at(x0 + 1, y0)) +
                       ty * ((1 - tx) * at(x0, y0 + 1) + tx * at(x0 + 1, y0 + 1));
      CHECK(std::fabs(turned.image.get(j * w + c, i * w + r, 0) * 255 - std::floor(v + 0.5)) <
            1e-9);
    }
}

TEST_CASE(
    "hexagonal and rotated grids: every fast path equals its reference, on every SIMD target") {
  std::mt19937 rng(20260601);
  for (int k = 0; k < 36; ++k) {
    const Case c = random_case(rng, k);
    const lf::LensletGrid& g = c.lf.grid;
    INFO(c.description);
    const int small = std::min(g.mi_width(), g.mi_height());
    const bool flip = c.lf.flip;
    // The parameters and the references once; the fast paths on each target.
    const lf::AvParams av{random_view(rng, g, 1, flip)};
    const lf::ImageF av_ref = lf::reference::render_av(c.lf, av);
    const int P = lftest::uniform(rng, 1, small);
    const lf::SspParams ssp{random_view(rng, g, P, flip), P};
    const lf::ImageF ssp_ref = lf::reference::render_ssp(c.lf, ssp);
    const int Ps = std::max(1, (lftest::uniform(rng, 1, small) - 1) | 1);
    const int Wmax = small % 2 ? small : small - 1;
    const int Ws = std::min(Wmax, Ps + 2 * lftest::uniform(rng, 0, 4));
    lf::SspbParams sspb{random_view(rng, g, Ws, flip), Ps, Ws};
    static const double kSigma[] = {1e-6, 0.7, 3, 8, 1e6};
    sspb.sigma_x = kSigma[lftest::uniform(rng, 0, 4)];
    sspb.sigma_y = kSigma[lftest::uniform(rng, 0, 4)];
    const lf::ImageF sspb_ref = lf::reference::render_sspb(c.lf, sspb);
    // Estimation: identical maps, alpha 0 and > 0; then DM and DB from it.
    lf::DisparityParams dp;
    dp.block = std::max(1, (small / 3) | 1);
    dp.alpha = k % 2 ? 0.0 : 0.0625;
    const lf::DisparityMap kr = lf::reference::estimate_disparity(c.lf, dp);
    lf::DisparityMap km = kr;
    for (int& v : km.k) v = std::min(v, small);  // patches that fit at the centre
    lf::DmParams dm{};
    dm.view.flip = flip;
    const lf::ImageF dm_ref = lf::reference::render_dm(c.lf, km, dm);
    lf::DisparityMap kodd = km;
    for (int& v : kodd.k) v = std::min(v, small % 2 ? small - 2 : small - 1);
    lf::DbParams db;
    db.view.flip = flip;
    db.wsp = 1 + 0.5 * lftest::uniform(rng, 0, 2);
    db.sigma_x = kSigma[lftest::uniform(rng, 0, 4)];
    db.sigma_y = kSigma[lftest::uniform(rng, 0, 4)];
    const bool db_fits = *std::min_element(kodd.k.begin(), kodd.k.end()) >= 0;
    const lf::ImageF db_ref = db_fits ? lf::reference::render_db(c.lf, kodd, db) : lf::ImageF{};
    lf::ImageF sspb_first, dm_first, db_first;  // the first target's
    lftest::for_each_simd_target([&] {
      CHECK(lf::max_abs_difference(lf::render_av(c.lf, av), av_ref) <= 1e-6);
      INFO("SSP P " << P);
      const lf::ImageF ssp_fast = lf::render_ssp(c.lf, ssp);
      CHECK(lf::max_abs_difference(ssp_fast, ssp_ref) <= 1e-6);
      // The output's size is what render_size says.
      lf::RenderSettings rs;
      rs.algorithm = lf::Algorithm::SSP;
      rs.patch = P;
      rs.view = ssp.view;
      const lf::RenderSize size = lf::render_size(c.lf, rs);
      CHECK(size.width == ssp_fast.width);
      CHECK(size.height == ssp_fast.height);
      INFO("SSPB P " << Ps << " W " << Ws << " sigma " << sspb.sigma_x << "," << sspb.sigma_y);
      const lf::ImageF sspb_fast = lf::render_sspb(c.lf, sspb);
      CHECK(lf::max_abs_difference(sspb_fast, sspb_ref) <= kHalfStep);
      if (sspb_first.pixels.empty()) sspb_first = sspb_fast;
      CHECK(lf::max_abs_difference(sspb_fast, sspb_first) == 0);
      CHECK(lf::estimate_disparity(c.lf, dp) == kr);
      const lf::ImageF dm_fast = lf::render_dm(c.lf, km, dm);
      CHECK(lf::max_abs_difference(dm_fast, dm_ref) <= kHalfStep);
      // Every target computes the same floats (gather_lerp's table lookups
      // and gathers included): the first target's output is the others'.
      if (dm_first.pixels.empty()) dm_first = dm_fast;
      CHECK(lf::max_abs_difference(dm_fast, dm_first) == 0);
      if (db_fits) {
        const lf::ImageF db_fast = lf::render_db(c.lf, kodd, db);
        CHECK(lf::max_abs_difference(db_fast, db_ref) <= kHalfStep);
        if (db_first.pixels.empty()) db_first = db_fast;
        CHECK(lf::max_abs_difference(db_fast, db_first) == 0);
      }
    });
  }
}

TEST_CASE("hexagonal estimation: every row kernel of the fast path equals the reference") {
  // The fast path sums 8-bit rows of up to 128 samples in 16-bit lanes
  // (padded to whole vectors inside the image, exactly sized at its end),
  // longer ones and 16-bit ones in 32 and 64 bits: blocks on both sides of
  // that bound, every channel count, with and without alpha and a disparity
  // limit; and samples of only 0 and 255, whose sums reach the bounds that
  // the 32-bit lanes of the factored kernel (regular arrays' diagonals) must
  // hold, on every SIMD target.
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(0, 1);
  struct Setup {
    double d;
    int channels, bits, block;
  };
  const Setup setups[] = {{23, 3, 8, 9},  {23, 1, 8, 11}, {57, 3, 8, 43}, {57, 3, 8, 41},
                          {57, 1, 8, 45}, {23, 4, 8, 7},  {23, 2, 16, 9}, {31, 3, 16, 13}};
  for (const Setup& k : setups)
    for (int variant = 0; variant < 4; ++variant) {
      lf::GridSpec s;
      s.layout = lf::GridLayout::Hexagonal;
      s.stagger = variant == 1 ? lf::Stagger::Columns : lf::Stagger::Rows;
      lf::regular_hex_pitch(s.stagger, k.d, s.pitch_x, s.pitch_y);
      s.origin_x = 2 + 3 * u(rng);
      s.origin_y = 2 + 3 * u(rng);
      const int W = int(k.d * 3.6) + 6, H = int(k.d * 3.2) + 6;
      // Random samples: many near-ties, so a wrong sum changes the map;
      // variant 3: 0 or 1 only, the largest differences.
      const lf::LightField lf = lftest::light_field_from(
          W, H, k.channels, k.bits, s,
          [&](int, int, int) { return variant == 3 ? double(u(rng) < 0.5) : u(rng); });
      CAPTURE(k.d);
      CAPTURE(k.channels);
      CAPTURE(k.bits);
      CAPTURE(k.block);
      CAPTURE(variant);
      lf::DisparityParams dp;
      dp.block = k.block;
      dp.alpha = variant == 2 ? 0.0 : 0.0625;
      if (variant == 1) dp.max_disparity = 3;
      const lf::DisparityMap ref = lf::reference::estimate_disparity(lf, dp);
      if (variant < 3) {
        CHECK(lf::estimate_disparity(lf, dp) == ref);
        continue;
      }
      lftest::for_each_simd_target([&] { CHECK(lf::estimate_disparity(lf, dp) == ref); });
    }
}

TEST_CASE("hexagonal grids: DM of a constant map is SSP") {
  std::mt19937 rng(3);
  const Case c = random_case(rng, 0);
  lf::DisparityMap k(c.lf.grid.rows(), c.lf.grid.cols(), 5);
  const lf::SspParams ssp{{0, 0, c.lf.flip}, 5};
  CHECK(lf::max_abs_difference(lf::render_dm(c.lf, k, {{0, 0, c.lf.flip}}),
                               lf::render_ssp(c.lf, ssp)) <= 1e-6);
}

TEST_CASE("hexagonal grids: the robust estimator finds K on 95 % of the textured MIs") {
  // docs/hexagonal-and-rotated-grids.md 6.1, on the bench's scene at a
  // smaller grid: staggered rows, columns, and a flipped camera.
  for (int variant = 0; variant < 3; ++variant) {
    CAPTURE(variant);
    lf::synth::Scene s = lf::synth::make_preset("two-planes", {37, 16, 18});
    s.noise = 2;
    s.grid.layout = lf::GridLayout::Hexagonal;
    s.grid.stagger = variant == 1 ? lf::Stagger::Columns : lf::Stagger::Rows;
    lf::regular_hex_pitch(s.grid.stagger, 37, s.grid.pitch_x, s.grid.pitch_y);
    s.flip = variant == 2;
    const lf::synth::SynthResult r = lf::synth::generate(s);
    lf::DisparityParams p;
    p.method = lf::DisparityMethod::Robust;
    const lf::DisparityMap k = lf::estimate_disparity(r.lf, p);
    CHECK(k == lf::reference::estimate_disparity(r.lf, p));  // the fast path, bit for bit
    int textured = 0, right = 0;
    for (size_t m = 0; m < r.truth.k.size(); ++m)
      if (r.truth.textured[m]) ++textured, right += k.k[m] == r.truth.k[m];
    CAPTURE(right);
    CAPTURE(textured);
    CHECK(right >= 0.95 * textured);
  }
}

TEST_CASE("hexagonal grids: the robust estimator's fast path is its reference, in range") {
  std::mt19937 rng(29);
  for (int k = 0; k < 8; ++k) {
    if (k % 3 == 2) continue;  // turned rectangular: the rectangular estimator's tests
    const Case c = random_case(rng, k);
    CAPTURE(c.description);
    lf::DisparityParams p;
    p.method = lf::DisparityMethod::Robust;
    if (k == 4) p.max_disparity = 2;
    const lf::DisparityMap m = lf::estimate_disparity(c.lf, p);
    // The fast path equals the reference bit for bit: K, Ks and Q.
    const lf::DisparityMap ref = lf::reference::estimate_disparity(c.lf, p);
    CHECK(m == ref);
    REQUIRE(m.rows == c.lf.grid.rows());
    REQUIRE(m.cols == c.lf.grid.cols());
    for (size_t i = 0; i < m.k.size(); ++i) {
      CHECK(m.k[i] >= m.search_lo);
      CHECK(m.k[i] <= m.search_hi);
      CHECK(std::fabs(m.subpixel[i] - m.k[i]) <= 0.5);
      CHECK(m.confidence[i] >= 0);
      CHECK(m.confidence[i] <= 1);
    }
    if (k == 4) CHECK(m.search_hi <= 2);
    // A flat image has no texture: no data term anywhere, no confidence.
    lf::LightField flat = lftest::light_field_from(
        c.lf.image.width(), c.lf.image.height(), c.lf.image.channels(), c.lf.image.bits(),
        c.lf.grid.spec(), [](int, int, int) { return 0.5; });
    flat.flip = c.lf.flip;
    const lf::DisparityMap f = lf::estimate_disparity(flat, p);
    CHECK(f.textureless == f.rows * f.cols);
  }
}

TEST_CASE("hexagonal grids refuse --subpixel and --region, a rotated grid renders a region") {
  std::mt19937 rng(5);
  const Case hex = random_case(rng, 0);
  const lf::DisparityMap k(hex.lf.grid.rows(), hex.lf.grid.cols(), 2);
  lf::DmParams dm{{0, 0, hex.lf.flip}};
  dm.region = {0, 0, 1, 1};
  CHECK(lftest::error_of([&] {
          lf::render_dm(hex.lf, k, dm);
        }).find("--region: defined on rectangular") == 0);
  CHECK(lftest::error_of([&] { lf::reference::render_dm(hex.lf, k, dm); }).find("--region:") == 0);
  lf::DbParams db;
  db.view = {0, 0, hex.lf.flip};
  db.subpixel = true;
  CHECK(lftest::error_of([&] {
          lf::render_db(hex.lf, k, db);
        }).find("--subpixel: defined on rectangular") == 0);
  lf::RenderSettings settings;
  settings.algorithm = lf::Algorithm::DM;
  settings.view = dm.view;
  settings.disparity = std::make_shared<const lf::DisparityMap>(k);
  settings.region = dm.region;
  CHECK(lftest::error_of([&] { lf::render_size(hex.lf, settings); }).find("--region:") == 0);

  // A rotated rectangular grid: the region is its part of the whole rendering.
  const Case rot = random_case(rng, 2);
  REQUIRE(!rot.lf.grid.rectilinear());
  CAPTURE(rot.description);
  const lf::DisparityMap k2(rot.lf.grid.rows(), rot.lf.grid.cols(), 2);
  lf::DmParams w{{0, 0, rot.lf.flip}};
  const lf::ImageF whole = lf::render_dm(rot.lf, k2, w);
  w.region = {1, 1, 2, 2};
  const lf::ImageF part = lf::render_dm(rot.lf, k2, w);
  const int M = lf::dm_layout(rot.lf.grid, k2, w).M;
  REQUIRE(part.width == 2 * M);
  REQUIRE(part.height == 2 * M);
  int differing = 0;
  for (int y = 0; y < part.height; ++y)
    for (int x = 0; x < part.width; ++x)
      for (int c = 0; c < part.channels; ++c)
        differing += part.at(x, y, c) != whole.at(x + M, y + M, c);
  CHECK(differing == 0);
}

TEST_CASE("hexagonal grids: SSP of a flat synthetic layer is its ground truth") {
  for (lf::Stagger st : {lf::Stagger::Rows, lf::Stagger::Columns})
    for (bool flip : {false, true}) {
      lf::synth::Scene s = lf::synth::make_preset("plane", {21, 6, 7});
      s.grid.layout = lf::GridLayout::Hexagonal;
      s.grid.stagger = st;
      lf::regular_hex_pitch(st, 21, s.grid.pitch_x, s.grid.pitch_y);
      s.flip = flip;
      const int P = s.layers[0].patch;
      const lf::synth::SynthResult r = lf::synth::generate(s);
      lf::RenderSettings rs;
      rs.algorithm = lf::Algorithm::SSP;
      rs.patch = P;
      const lf::ImageF out = lf::render(r.lf, rs), truth = lf::synth::render_all_in_focus(s, P);
      CHECK(out.width == truth.width);
      CHECK(out.height == truth.height);
      // Exact but for the half cells at the raster's ragged ends.
      CHECK(lf::max_abs_difference(lf::interior(out, P), lf::interior(truth, P)) <=
            kHalfStep + 1e-6);
    }
}

TEST_CASE(
    "hexagonal and rotated grids: the estimation finds K about as well as on a rectangular grid") {
  // The same scene on a rectangular, a hexagonal and a turned grid: the share
  // of textured MIs with the right K (occlusion edges make all three miss some).
  int right[3] = {}, textured = 0;
  for (int kind = 0; kind < 3; ++kind) {
    lf::synth::Scene s = lf::synth::make_preset("two-planes", {27, 10, 12});
    if (kind == 1) {
      s.grid.layout = lf::GridLayout::Hexagonal;
      lf::regular_hex_pitch(lf::Stagger::Rows, 27, s.grid.pitch_x, s.grid.pitch_y);
    } else if (kind == 2) {
      s.grid.rotation = 1.5;
      s.grid.origin_x = 12;
    }
    const lf::synth::SynthResult r = lf::synth::generate(s);
    const lf::DisparityMap k = lf::estimate_disparity(r.lf, lf::DisparityParams{});
    textured = 0;
    for (size_t m = 0; m < k.k.size(); ++m)
      if (r.truth.textured[m]) ++textured, right[kind] += k.k[m] == r.truth.k[m];
  }
  MESSAGE("right K of " << textured << ": rectangular " << right[0] << ", hexagonal " << right[1]
                        << ", turned " << right[2]);
  CHECK(right[0] >= 0.75 * textured);
  CHECK(right[1] >= 0.9 * right[0]);
  CHECK(right[2] >= 0.95 * right[0]);
}
