#pragma once
// Finding a lenslet image's grid by itself (docs/calibrate.md): layout,
// pitches, rotation, origin from the periodic gaps and rims (of a white image
// when one is given), flip by comparing the seams of SSP both ways.
#include <string>

#include "lfview/image/image.hpp"
#include "lfview/render/camera.hpp"

namespace lf {

struct GridFinding {
  Camera camera;
  double confidence = 0;  // 0..1
  double residual = 0;    // RMS of the MI centres against the fitted lattice, pixels
  int measured = 0;       // MIs measured (docs/calibrate.md 4)
  int kept = 0;           // of them, those the lattice was fitted to
  double seam_plain = 0, seam_flipped = 0;  // SSP seam ratios (section 6)
};

// `image` is the lenslet image (flip is decided on it), `white` an optional
// white image of the same size for the lattice (empty: the lenslet image).
// `source` names the file in the InputError for an image with no periodic
// structure.
GridFinding find_grid(const Image& image, const Image* white, const std::string& source);

// The seam ratio of an SSP rendering with cells of P on `grid`: the mean
// absolute step across cell borders over the mean step inside cells.
double seam_ratio(const ImageF& rendering, const LensletGrid& grid, int patch);

}  // namespace lf
