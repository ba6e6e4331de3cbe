#pragma once
// Which micro image (MI) a pixel of the raw lenslet image belongs to, for the
// viewer's status bar. With a fractional pitch the blocks are placed at
// rounded positions (spec section 1), so some pixels between blocks belong to
// no MI; pixels right of or below the grid belong to none either.
#include <optional>

#include "lfview/render/geometry.hpp"

namespace lf {

struct MiHit {
  int row, col;  // the MI (i, j)
  int r, c;      // the pixel inside its w x h block
};

std::optional<MiHit> locate_mi(const LensletGrid& grid, int x, int y);

// The output cell (i, j) and the pixel inside it for a rendering with
// cell x cell pixels per MI (AV: 1; SSP, SSPB: P; DM, DB: M).
std::optional<MiHit> locate_cell(const LensletGrid& grid, int cell, int x, int y);

}  // namespace lf
