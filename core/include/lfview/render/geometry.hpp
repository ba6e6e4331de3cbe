#pragma once
// Light-field geometry (shared/spec/algorithms.md section 1): where each micro
// image (MI) lies in the lenslet image, and where a block sits inside an MI.
#include <string>

#include "lfview/image/image.hpp"

namespace lf {

// The grid as the user gives it: pitch (px, py) and origin (ox, oy) in pixels,
// all of them possibly fractional.
struct GridSpec {
  double pitch_x = 0, pitch_y = 0;
  double origin_x = 0, origin_y = 0;
};

// The resolved grid of whole MI blocks inside a W x H image.
class LensletGrid {
 public:
  LensletGrid() = default;
  // Throws InputError when the spec is invalid or no MI fits in the image.
  LensletGrid(int image_width, int image_height, const GridSpec& spec);

  const GridSpec& spec() const { return spec_; }
  int mi_width() const { return mi_w_; }   // floor(px): the sampled block
  int mi_height() const { return mi_h_; }  // floor(py)
  int rows() const { return rows_; }
  int cols() const { return cols_; }
  int center_row() const { return mi_h_ / 2; }
  int center_col() const { return mi_w_ / 2; }
  // Top-left pixel of MI (i, j): nearest integer of origin + index * pitch.
  int mi_top(int i) const;
  int mi_left(int j) const;
  // Pixels right of / below the last whole MI, which are ignored.
  int margin_right() const { return image_w_ - (mi_left(cols_ - 1) + mi_w_); }
  int margin_bottom() const { return image_h_ - (mi_top(rows_ - 1) + mi_h_); }
  int image_width() const { return image_w_; }
  int image_height() const { return image_h_; }

 private:
  GridSpec spec_;
  int image_w_ = 0, image_h_ = 0, mi_w_ = 0, mi_h_ = 0, rows_ = 0, cols_ = 0;
};

// Where the renderers look inside each MI: the point of view offsets from the
// MI centre (thesis eq. 22-23) and the Keplerian 180-degree flip.
struct ViewParams {
  int pov_row = 0, pov_col = 0;
  bool flip = false;
  bool operator==(const ViewParams&) const = default;
};

// Top-left corner, inside the MI, of an n x n block centred on the PoV centre
// (centre - n/2, integer division: the anchor of AV, SSP, DM and odd blocks).
struct BlockOrigin {
  int row, col;
};
BlockOrigin block_origin(const LensletGrid& grid, const ViewParams& view, int n);

// Throws InputError unless an n x n block at the PoV fits in every MI. `what`
// names the block in the message ("--ps 9 (patch size)").
void require_block_fits(const LensletGrid& grid, const ViewParams& view, int n,
                        const std::string& what);

// The largest odd size of a block centred on the PoV centre that fits the MI.
int largest_odd_block(const LensletGrid& grid, const ViewParams& view);

// Largest odd integer <= x + 1e-9 (spec section 4, "rounded down to odd").
int floor_to_odd(double x);

// A lenslet image together with its grid.
// A lenslet image together with its camera: the grid (pitch, origin) and the
// flip. lf::render takes the flip from here, never from a tab's settings.
struct LightField {
  Image image;
  LensletGrid grid;
  bool flip = false;  // Keplerian camera: every patch rotated 180 degrees
};

}  // namespace lf
