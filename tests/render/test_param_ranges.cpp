// The viewer's parameter ranges: every value a control can reach renders,
// and the values just outside do not (core/lfview/param_ranges.hpp).
#include <doctest/doctest.h>

#include "lfview/render/param_ranges.hpp"
#include "lfview/synth/demo.hpp"
#include "lfview/util/error.hpp"

namespace {

bool renders(const lf::LightField& lf, const lf::RenderSettings& s) {
  try {
    lf::render(lf, s);
    return true;
  } catch (const lf::InputError&) {
    return false;
  }
}

const lf::LightField& small_lf() {
  static const lf::LightField lf = lf::make_demo_light_field({15, 3, 4});
  return lf;
}

}  // namespace

TEST_CASE("default settings are valid and use the spec's defaults") {
  const lf::LensletGrid g(74 * 4, 74 * 3, lf::GridSpec{74, 74, 0, 0});
  const lf::RenderSettings s = lf::default_settings(g, lf::Algorithm::SSPB);
  CHECK(s.patch == 13);
  CHECK(s.window == 0);
  CHECK(s.block == 27);
  CHECK(lf::settings_valid(g, s));
  CHECK(lf::max_disparity(g, s.view, 27) == 24);  // spec section 5: 24 for 74-px MIs and B = 27
}

TEST_CASE("IntRange::clamp snaps into the range and to odd values") {
  const lf::IntRange r{1, 9, true};
  CHECK(r.clamp(4) == 3);
  CHECK(r.clamp(0) == 1);
  CHECK(r.clamp(12) == 9);
  CHECK(lf::IntRange{2, 9, true}.clamp(2) == 3);
  CHECK(lf::IntRange{1, 9, false}.clamp(4) == 4);
}

TEST_CASE(
    "every value inside the texture renderers' ranges renders, the ones outside are rejected") {
  const lf::LightField& lf = small_lf();
  for (lf::Algorithm a : {lf::Algorithm::AV, lf::Algorithm::SSP, lf::Algorithm::SSPB}) {
    for (int window : {0, 9}) {
      lf::RenderSettings s = lf::default_settings(lf.grid, a);
      s.window = a == lf::Algorithm::SSPB ? window : 0;
      s = lf::make_valid(lf.grid, s);
      const lf::ParamRanges r = lf::param_ranges(lf.grid, s);
      CAPTURE(lf::algorithm_name(a));
      CAPTURE(window);
      for (int v = r.pov_row.lo - 1; v <= r.pov_row.hi + 1; ++v) {
        lf::RenderSettings t = s;
        t.view.pov_row = v;
        CHECK(renders(lf, t) == r.pov_row.contains(v));
        CHECK(lf::settings_valid(lf.grid, t) == r.pov_row.contains(v));
      }
      if (a == lf::Algorithm::AV) continue;
      for (int v = 0; v <= r.patch.hi + 2; ++v) {
        lf::RenderSettings t = s;
        t.patch = v;
        if (v == 0) continue;  // 0 means "default" to lf::render
        CHECK(renders(lf, t) == r.patch.contains(v));
      }
    }
  }
}

TEST_CASE("make_valid repairs settings from another grid") {
  const lf::LensletGrid big(74 * 4, 74 * 3, lf::GridSpec{74, 74, 0, 0});
  lf::RenderSettings s = lf::default_settings(big, lf::Algorithm::SSPB);
  s.patch = 41;
  s.window = 61;
  s.view.pov_row = 6;
  const lf::LightField& lf = small_lf();
  const lf::RenderSettings v = lf::make_valid(lf.grid, s);
  CHECK(lf::settings_valid(lf.grid, v));
  CHECK(renders(lf, v));
  CHECK(v.patch % 2 == 1);
}

TEST_CASE("DM/DB PoV range keeps the largest possible disparity patch inside the MI") {
  const lf::LensletGrid g(37 * 4, 37 * 3, lf::GridSpec{37, 37, 0, 0});
  lf::RenderSettings s = lf::default_settings(g, lf::Algorithm::DM);
  CHECK(s.block == 13);
  const lf::ParamRanges r = lf::param_ranges(g, s);
  CHECK(r.pov_col.lo < 0);
  CHECK(r.pov_col.hi > 0);
  for (int v = r.pov_col.lo; v <= r.pov_col.hi; ++v) {
    lf::ViewParams view;
    view.pov_col = v;
    const int p = lf::max_disparity(g, view, s.block);
    const lf::BlockOrigin o = lf::block_origin(g, view, p);
    CHECK(o.col >= 0);
    CHECK(o.col + p <= 37);
  }
}
