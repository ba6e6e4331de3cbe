// The output raster of a hexagonal grid (lfview/render/hex_raster.hpp).
#include "lfview/render/hex_raster.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace lf {

HexRaster::HexRaster(int rows, int cols, double rho, int shift0, int cell)
    : rows_(rows), cols_(cols), s0_(shift0), p_(cell), rho_(rho) {
  half_ = int(std::floor(p_ / 2.0 + 0.5));
  tops_.resize(size_t(rows_));
  for (int i = 0; i < rows_; ++i) tops_[i] = int(std::floor(i * rho_ * p_ + 0.5));
  bool any_shifted = false;
  for (int i = 0; i < rows_ && i < 2; ++i) any_shifted = any_shifted || shifted(i);
  width_ = cols_ * p_ + (any_shifted ? half_ : 0);
  height_ = tops_[rows_ - 1] + p_;
}

HexRaster HexRaster::of(const LensletGrid& g, int cell) {
  const GridSpec& s = g.spec();
  const bool rows = s.stagger == Stagger::Rows;
  return rows ? HexRaster(g.rows(), g.cols(), s.pitch_y / s.pitch_x, g.shifted(0), cell)
              : HexRaster(g.cols(), g.rows(), s.pitch_x / s.pitch_y, g.shifted(0), cell);
}

std::pair<int, int> HexRaster::owner(int x, int y) const {
  // The nearest row by its cell centre, then the rows around it.
  const int guess = int(std::floor((y + 0.5 - p_ / 2.0) / (rho_ * p_) + 0.5));
  long best = std::numeric_limits<long>::max();
  std::pair<int, int> who{0, 0};
  for (int i = std::max(0, std::min(rows_ - 1, guess) - 1);
       i <= std::min(rows_ - 1, std::max(0, guess) + 1); ++i) {
    const long dy = 2L * y + 1 - 2L * tops_[i] - p_;
    const int base = int(std::floor(double(x - (shifted(i) ? half_ : 0)) / p_));
    for (int j = std::max(0, std::min(cols_ - 1, base) - 1);
         j <= std::min(cols_ - 1, std::max(0, base) + 1); ++j) {
      const long dx = 2L * x + 1 - 2L * cell_left(i, j) - p_;
      const long d = dx * dx + dy * dy;
      if (d < best) {  // strict: the first (smallest i, then j) wins ties
        best = d;
        who = {i, j};
      }
    }
  }
  return who;
}

}  // namespace lf
