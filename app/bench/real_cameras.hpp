#pragma once
// `lfview bench --real-cameras N` (issue 13's accuracy rows): `calibrate` on N
// random synthetic cameras (rectangular and hexagonal, pitch 15..80, rotation
// within +-2 degrees, random origin, noise 2, vignetting 0.5, 5 % dead MIs),
// from the lenslet image alone and with its white image; the real image; and
// hexagonal and rotated scenes against the same scene on a rectangular grid
// (K right on textured MIs, DB's PSNR, render times).
#include <string>

namespace lfapp::bench {

// Runs them and returns the report (markdown); `seed` picks the cameras;
// `real_image` is the real lenslet image's path (empty: that row is skipped).
std::string run_real_cameras(int count, unsigned seed, const std::string& real_image,
                             bool progress);

// Issue 13's speed point (app/bench/grid_speed.cpp): the portrait preset at
// thesis size on rectangular, hexagonal (the same pixel count) and rotated
// grids, the five fast paths' times (medians of `repeats`) and their ratios.
std::string run_grid_speed_at_thesis_size(int repeats, bool progress);

}  // namespace lfapp::bench
