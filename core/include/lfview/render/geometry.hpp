#pragma once
// Light-field geometry (shared/spec/algorithms.md section 1): where each micro
// image (MI) lies in the lenslet image, and where a block sits inside an MI.
#include <array>
#include <memory>
#include <string>

#include "lfview/image/image.hpp"

namespace lf {

// How the micro lenses are arranged (docs/hexagonal-and-rotated-grids.md 1).
enum class GridLayout { Rectangular, Hexagonal };
// Hexagonal grids: every other row is shifted by half a pitch along the row,
// or every other column down the column.
enum class Stagger { Rows, Columns };

// A point in image pixels (pixel-centre coordinates where it is an MI centre).
struct PointD {
  double x = 0, y = 0;
};

// The grid as the user gives it: pitch (px, py) and origin (ox, oy) in pixels,
// all of them possibly fractional; the layout, its rotation and the lens
// types. The defaults are the spec's rectangular, axis-aligned grid.
struct GridSpec {
  double pitch_x = 0, pitch_y = 0;
  double origin_x = 0, origin_y = 0;
  GridLayout layout = GridLayout::Rectangular;
  Stagger stagger = Stagger::Rows;  // hexagonal only
  bool shift_odd = true;            // hexagonal: odd rows (columns) shifted; false: even ones
  double rotation = 0;              // degrees, -45..45, positive clockwise as displayed
  int lens_types = 1;               // 1, or 3 for multi-focus arrays
  // The types of MIs (0, 0), (0, 1), (0, 2) (columns staggered: (0, 0), (1, 0),
  // (2, 0)), a permutation of 0, 1, 2; the rest follows (section 8).
  std::array<int, 3> first_types{0, 1, 2};
  // At most this many rows and columns (0: as many as fit): a synthetic
  // camera's own grid, which a turned lattice would otherwise extend.
  int grid_rows = 0, grid_cols = 0;

  bool hexagonal() const { return layout == GridLayout::Hexagonal; }
  // Rectangular and unrotated: the spec's grid, read by the spec's paths.
  bool rectilinear() const { return layout == GridLayout::Rectangular && rotation == 0; }
  bool operator==(const GridSpec&) const = default;
};

// The lattice point L(i, j) = origin + R a(i, j) of any spec (section 1.1),
// the block size it samples and the corner (nearest pixel) of MI (i, j).
PointD lattice_point(const GridSpec& spec, int i, int j);
void mi_block_size(const GridSpec& spec, int& w, int& h);

// The resolved grid of whole MI blocks inside a W x H image.
class LensletGrid {
 public:
  LensletGrid() = default;
  // Throws InputError when the spec is invalid or no MI fits in the image.
  LensletGrid(int image_width, int image_height, const GridSpec& spec);

  const GridSpec& spec() const { return spec_; }
  bool rectilinear() const { return spec_.rectilinear(); }
  bool hexagonal() const { return spec_.hexagonal(); }
  // The sampled block: floor(px) x floor(py), or floor(D) square (hexagonal).
  int mi_width() const { return mi_w_; }
  int mi_height() const { return mi_h_; }
  int rows() const { return rows_; }
  int cols() const { return cols_; }
  int center_row() const { return mi_h_ / 2; }
  int center_col() const { return mi_w_ / 2; }
  // Top-left pixel of MI (i, j): nearest integer of origin + index * pitch.
  // These two are the spec's separable placement: rectilinear grids only.
  int mi_top(int i) const;
  int mi_left(int j) const;
  // Any grid: the lattice point L(i, j) = origin + R a(i, j), the block's
  // top-left pixel (its nearest integer) and the MI centre C(i, j) in
  // pixel-centre coordinates (docs/hexagonal-and-rotated-grids.md 1.1).
  PointD lattice_point(int i, int j) const;
  int mi_left(int i, int j) const;
  int mi_top(int i, int j) const;
  PointD mi_centre(int i, int j) const;
  // s(i) (rows staggered) or t(j) (columns): 1 for a shifted row (column).
  int shifted(int line) const;
  // 0 for single-focus arrays; 0..2 for three lens types (section 8).
  int lens_type(int i, int j) const;
  // Pixels right of / below the last whole MI, which are ignored (rectilinear grids).
  int margin_right() const { return image_w_ - (mi_left(cols_ - 1) + mi_w_); }
  int margin_bottom() const { return image_h_ - (mi_top(rows_ - 1) + mi_h_); }
  int image_width() const { return image_w_; }
  int image_height() const { return image_h_; }

 private:
  void resolve_general();
  bool fits(int i, int j) const;
  int fitting_run(int i, int limit) const;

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
  // The camera's vignetting model strength (its camera file's "vignetting",
  // fitted by calibrate), 0: none; and whether it is divided out
  // (--devignette, docs/devignetting.md): from `image` on rectangular,
  // unrotated grids, then `undivided` keeps the decoded image, so that a new
  // camera (lf::with_camera) divides that again; from `stack` otherwise.
  double vignetting = 0;
  bool devignetted = false;
  std::shared_ptr<const Image> undivided;
  // Hexagonal or rotated grids: the micro-image stack the renderers read
  // (lfview/render/mi_stack.hpp), attached when the light field is opened;
  // null otherwise (then built on demand).
  std::shared_ptr<const LightField> stack;
};

}  // namespace lf
