#include "lfview/render/param_ranges.hpp"

#include <algorithm>
#include <cmath>

namespace lf {
namespace {

int min_side(const LensletGrid& g) {
  return std::min(g.mi_width(), g.mi_height());
}

// An n x n block anchored at centre - n/2 (block_origin) lies inside the MI.
bool block_fits(const LensletGrid& g, const ViewParams& v, int n) {
  if (n < 1 || n > min_side(g)) return false;
  const BlockOrigin o = block_origin(g, v, n);
  return o.row >= 0 && o.col >= 0 && o.row + n <= g.mi_height() && o.col + n <= g.mi_width();
}

bool sigma_ok(double s) {
  return std::isfinite(s) && s > 0;
}

// The contiguous run of values around s.*field that keeps s valid.
template <class Field>
IntRange scan(const LensletGrid& g, RenderSettings s, Field field, int lo_limit, int hi_limit,
              bool odd) {
  const int v = s.*field, step = odd ? 2 : 1;
  IntRange r{v, v, odd};
  auto valid_at = [&](int x) {
    s.*field = x;
    return settings_valid(g, s);
  };
  while (r.lo - step >= lo_limit && valid_at(r.lo - step)) r.lo -= step;
  while (r.hi + step <= hi_limit && valid_at(r.hi + step)) r.hi += step;
  return r;
}

template <class Field>
IntRange scan_view(const LensletGrid& g, const RenderSettings& s, Field field) {
  IntRange r{0, 0, false};
  const int v = s.view.*field, limit = std::max(g.mi_width(), g.mi_height());
  RenderSettings t = s;
  auto valid_at = [&](int x) {
    t.view.*field = x;
    return settings_valid(g, t);
  };
  r.lo = r.hi = v;
  while (r.lo - 1 >= -limit && valid_at(r.lo - 1)) --r.lo;
  while (r.hi + 1 <= limit && valid_at(r.hi + 1)) ++r.hi;
  return r;
}

}  // namespace

int IntRange::clamp(int v) const {
  v = std::clamp(v, lo, hi);
  if (odd && v % 2 == 0) v = v - 1 >= lo ? v - 1 : v + 1;
  return v;
}

int max_disparity(const LensletGrid& g, const ViewParams& v, int block) {
  const int row = g.center_row() + v.pov_row - (block - 1) / 2;
  const int col = g.center_col() + v.pov_col - (block - 1) / 2;
  int d = 0;
  if (g.cols() > 1) d = std::max({d, col, g.mi_width() - block - col});
  if (g.rows() > 1) d = std::max({d, row, g.mi_height() - block - row});
  return d;
}

bool settings_valid(const LensletGrid& g, const RenderSettings& s) {
  const ViewParams& v = s.view;
  switch (s.algorithm) {
    case Algorithm::AV:
      return block_fits(g, v, 1);
    case Algorithm::SSP:
      return block_fits(g, v, s.patch);
    case Algorithm::SSPB: {
      if (s.patch % 2 == 0 || !block_fits(g, v, s.patch)) return false;
      const int w = s.window ? s.window : default_window(g, v, s.patch);
      return w % 2 != 0 && w >= s.patch && block_fits(g, v, w) && sigma_ok(s.sigma_x) &&
             sigma_ok(s.sigma_y);
    }
    case Algorithm::DM:
    case Algorithm::DB: {
      if (s.block % 2 == 0 || !block_fits(g, v, s.block) || !(s.alpha >= 0) ||
          !std::isfinite(s.alpha))
        return false;
      int p = std::max(1, max_disparity(g, v, s.block));
      if (s.algorithm == Algorithm::DB) {
        if (p % 2 == 0) ++p;
        if (!(s.wsp >= 1) || !std::isfinite(s.wsp) || !sigma_ok(s.sigma_x) || !sigma_ok(s.sigma_y))
          return false;
      }
      return block_fits(g, v, p);
    }
  }
  return false;
}

RenderSettings default_settings(const LensletGrid& g, Algorithm a) {
  RenderSettings s;
  s.algorithm = a;
  return make_valid(g, s);
}

ParamRanges param_ranges(const LensletGrid& g, const RenderSettings& s) {
  ParamRanges r;
  const int m = min_side(g);
  r.pov_row = scan_view(g, s, &ViewParams::pov_row);
  r.pov_col = scan_view(g, s, &ViewParams::pov_col);
  const bool odd_patch = s.algorithm == Algorithm::SSPB;
  r.patch = scan(g, s, &RenderSettings::patch, 1, m, odd_patch);
  if (s.window)
    r.window = scan(g, s, &RenderSettings::window, 1, m, true);
  else
    r.window = {s.patch, largest_odd_block(g, s.view), true};
  r.block = scan(g, s, &RenderSettings::block, 1, m, true);
  return r;
}

RenderSettings make_valid(const LensletGrid& g, RenderSettings s) {
  const int m = min_side(g);
  const bool odd_patch = s.algorithm == Algorithm::SSPB;
  if (s.patch <= 0) s.patch = default_patch(g);
  s.patch = IntRange{1, m, odd_patch}.clamp(s.patch);
  if (s.window) s.window = IntRange{s.patch, m % 2 ? m : m - 1, true}.clamp(s.window);
  if (s.block <= 0) s.block = default_block(g);
  s.block = IntRange{1, m, true}.clamp(s.block);
  if (!sigma_ok(s.sigma_x)) s.sigma_x = kDefaultSigma;
  if (!sigma_ok(s.sigma_y)) s.sigma_y = kDefaultSigma;
  if (!(s.alpha >= 0) || !std::isfinite(s.alpha)) s.alpha = 0.0625;
  if (!(s.wsp >= 1) || !std::isfinite(s.wsp)) s.wsp = 2.0;
  if (settings_valid(g, s)) return s;
  s.view.pov_row = s.view.pov_col = 0;
  s.window = 0;
  const int step = odd_patch ? 2 : 1;
  while (!settings_valid(g, s) && s.patch - step >= 1) s.patch -= step;
  while (!settings_valid(g, s) && s.block - 2 >= 1) s.block -= 2;
  return s;
}

}  // namespace lf
