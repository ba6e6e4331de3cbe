#include "lfview/render/geometry.hpp"

#include <algorithm>
#include <cmath>

#include "lfview/util/error.hpp"
#include "lfview/util/format.hpp"
#include "lfview/util/numbers.hpp"

namespace lf {

LensletGrid::LensletGrid(int image_width, int image_height, const GridSpec& spec)
    : spec_(spec), image_w_(image_width), image_h_(image_height) {
  // Every check happens on the doubles, before any conversion to int: a
  // pitch or origin beyond the image would overflow it (3e9, 1e300).
  const std::string mi = "--mi " + fmt_exact(spec.pitch_x) +
                         (spec.pitch_y == spec.pitch_x ? "" : "x" + fmt_exact(spec.pitch_y));
  const std::string size = std::to_string(image_width) + "x" + std::to_string(image_height);
  if (!(spec.pitch_x >= 1 && spec.pitch_x <= image_width && spec.pitch_y >= 1 &&
        spec.pitch_y <= image_height))
    throw InputError(mi + ": the micro-image pitch must be 1.." + std::to_string(image_width) +
                     " x 1.." + std::to_string(image_height) + " pixels (at most the " + size +
                     " image)");
  const double max_x = image_width - std::floor(spec.pitch_x),
               max_y = image_height - std::floor(spec.pitch_y);
  // MI (0, 0) starts at the nearest pixel of the origin.
  if (!(spec.origin_x >= 0 && std::floor(spec.origin_x + 0.5) <= max_x && spec.origin_y >= 0 &&
        std::floor(spec.origin_y + 0.5) <= max_y))
    throw InputError("--offset " + fmt_exact(spec.origin_x) + "," + fmt_exact(spec.origin_y) +
                     ": the grid origin must be 0.." + fmt_exact(max_x) + ", 0.." +
                     fmt_exact(max_y) + " with " + mi +
                     " so that one whole micro image fits in the " + size + " image");
  mi_w_ = int(std::floor(spec.pitch_x));
  mi_h_ = int(std::floor(spec.pitch_y));
  // Count the MIs whose whole block lies inside the image.
  while (mi_left(cols_) + mi_w_ <= image_w_) ++cols_;
  while (mi_top(rows_) + mi_h_ <= image_h_) ++rows_;
  if (rows_ == 0 || cols_ == 0)
    throw InputError("--mi " + fmt_num(spec.pitch_x) + "x" + fmt_num(spec.pitch_y) +
                     " with --offset " + fmt_num(spec.origin_x) + "," + fmt_num(spec.origin_y) +
                     ": no whole micro image fits in the " + std::to_string(image_width) + "x" +
                     std::to_string(image_height) +
                     " image; the pitch plus origin must be at most the image size");
}

int LensletGrid::mi_top(int i) const {
  return int(std::floor(spec_.origin_y + i * spec_.pitch_y + 0.5));
}
int LensletGrid::mi_left(int j) const {
  return int(std::floor(spec_.origin_x + j * spec_.pitch_x + 0.5));
}

BlockOrigin block_origin(const LensletGrid& grid, const ViewParams& view, int n) {
  return {grid.center_row() + view.pov_row - n / 2, grid.center_col() + view.pov_col - n / 2};
}

void require_block_fits(const LensletGrid& grid, const ViewParams& view, int n,
                        const std::string& what) {
  const int h = grid.mi_height(), w = grid.mi_width();
  if (n < 1 || n > std::min(w, h))
    throw InputError(what + ": must be 1.." + std::to_string(std::min(w, h)) + " for " +
                     std::to_string(w) + "x" + std::to_string(h) + " micro images");
  BlockOrigin o = block_origin(grid, view, n);
  // Valid PoV offsets for this block: origin in [0, size - n].
  const int lo_r = n / 2 - grid.center_row(), hi_r = h - n + n / 2 - grid.center_row();
  const int lo_c = n / 2 - grid.center_col(), hi_c = w - n + n / 2 - grid.center_col();
  if (o.row < 0 || o.row + n > h || o.col < 0 || o.col + n > w)
    throw InputError("--pov " + std::to_string(view.pov_row) + "," + std::to_string(view.pov_col) +
                     ": a block of " + std::to_string(n) + " (" + what +
                     ") leaves the micro image; valid rows " + std::to_string(lo_r) + ".." +
                     std::to_string(hi_r) + ", columns " + std::to_string(lo_c) + ".." +
                     std::to_string(hi_c));
}

int largest_odd_block(const LensletGrid& grid, const ViewParams& view) {
  const int r = grid.center_row() + view.pov_row, c = grid.center_col() + view.pov_col;
  const int half = std::min({r, grid.mi_height() - 1 - r, c, grid.mi_width() - 1 - c});
  return half < 0 ? 0 : 2 * half + 1;
}

int floor_to_odd(double x) {
  int f = int(std::floor(x + 1e-9));
  return (f % 2 != 0) ? f : f - 1;
}

}  // namespace lf
