#pragma once
// The valid range of every rendering parameter given the others (spec
// sections 1-7; thesis eq. 22-30), so that the viewer's controls can only
// produce values the renderers accept: a slider spans exactly its range.
#include "lfview/render/algorithms.hpp"
#include "lfview/render/disparity.hpp"  // default_block

namespace lf {

struct IntRange {
  int lo = 0, hi = 0;
  bool odd = false;  // only odd values are valid
  bool contains(int v) const { return v >= lo && v <= hi && (!odd || v % 2 != 0); }
  // The nearest valid value (odd ones round down, or up at the bottom).
  int clamp(int v) const;
};

// Defaults (spec): PS the largest odd <= min(w, h)/5; block the largest odd
// <= 3 min(w, h)/8 (lf::default_block); WS 0 = automatic (eq. 31); sigma 8,
// alpha 1/16, WSP 2.
// Settings for `algorithm` with every default resolved to a number (window
// stays 0, meaning automatic); always valid for the grid.
RenderSettings default_settings(const LensletGrid& grid, Algorithm algorithm);

// The largest disparity the estimator can report at this PoV and block size
// (the largest candidate offset, spec section 5); 0 for a single MI.
int max_disparity(const LensletGrid& grid, const ViewParams& view, int block);

// True when every block the algorithm reads lies inside the MI and every
// parameter is in range: lf::render will not reject these settings. For DM
// and DB this holds for any disparity map the estimator can produce.
bool settings_valid(const LensletGrid& grid, const RenderSettings& s);

// Each range holds the values that keep settings_valid true with the other
// parameters as they are (the contiguous run around the current value).
struct ParamRanges {
  IntRange pov_row, pov_col, patch, window, block;
};
ParamRanges param_ranges(const LensletGrid& grid, const RenderSettings& s);

// Brings settings into range (after another light field was selected, say):
// resolves zeros, snaps to odd, then falls back to the centre PoV and smaller
// sizes until settings_valid holds.
RenderSettings make_valid(const LensletGrid& grid, RenderSettings s);

// The slider limits for the real-valued parameters. sigma is valid for any
// finite value > 0; the viewer offers 0.01..1000 on a logarithmic slider.
constexpr double kSigmaMin = 0.01, kSigmaMax = 1000;
constexpr double kAlphaMax = 2, kWspMax = 4;

}  // namespace lf
