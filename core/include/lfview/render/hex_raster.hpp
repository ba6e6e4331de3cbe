#pragma once
// The output raster of a hexagonal grid (docs/hexagonal-and-rotated-grids.md
// section 3): the cell of every MI at cell size P, the raster's size and the
// owner of every output pixel (the MI with the nearest cell centre). Written
// for staggered rows; a grid with staggered columns uses it transposed. The
// renderers and the synthetic ground truth share it.
#include <utility>
#include <vector>

#include "lfview/render/geometry.hpp"

namespace lf {

class HexRaster {
 public:
  // rows x cols MIs, row spacing rho (py / px), `shift0` = s(0) (1 when row 0
  // is a shifted one), cell size P >= 1.
  HexRaster(int rows, int cols, double rho, int shift0, int cell);
  // The raster of a grid with staggered rows (or, transposed, columns).
  static HexRaster of(const LensletGrid& grid, int cell);

  int cell() const { return p_; }
  int rows() const { return rows_; }
  int cols() const { return cols_; }
  int width() const { return width_; }
  int height() const { return height_; }
  int shifted(int i) const { return (i % 2 == 0) == (s0_ == 1) ? 1 : 0; }
  // Top-left output pixel of MI (i, j)'s cell: floor((j + s(i)/2) P + 0.5), floor(i rho P + 0.5)
  // (the first is j P + floor(s P / 2 + 0.5), exactly).
  int cell_left(int i, int j) const { return j * p_ + (shifted(i) ? half_ : 0); }
  int cell_top(int i) const { return tops_[i]; }
  // The MI whose cell centre is nearest output pixel (x, y) (exact integer
  // distances; ties to the smaller i, then j). Any (x, y) of the raster.
  std::pair<int, int> owner(int x, int y) const;

 private:
  int rows_, cols_, s0_, p_, half_;  // half_: floor(P/2 + 0.5), the shift of a shifted row
  double rho_;
  int width_ = 0, height_ = 0;
  std::vector<int> tops_;
};

}  // namespace lf
