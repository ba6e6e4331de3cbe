#include "lfview/render/geometry.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <vector>

#include "lfview/util/error.hpp"
#include "lfview/util/format.hpp"
#include "lfview/util/numbers.hpp"

namespace lf {

namespace {

void require_lens_types(const GridSpec& s) {
  if (s.lens_types != 1 && s.lens_types != 3)
    throw InputError("lens_types: " + std::to_string(s.lens_types) + " types; valid: 1 or 3");
  if (s.lens_types == 3) {
    std::array<int, 3> sorted = s.first_types;
    std::sort(sorted.begin(), sorted.end());
    if (sorted != std::array<int, 3>{0, 1, 2})
      throw InputError(
          "lens_types: the types of the first three MIs must be a permutation of "
          "0, 1, 2");
  }
}

std::string grid_words(const GridSpec& s) {
  if (!s.hexagonal()) return "rectangular";
  return std::string("hexagonal (") + (s.stagger == Stagger::Rows ? "rows" : "columns") +
         " staggered, " + (s.shift_odd ? "odd" : "even") + " shifted)";
}

}  // namespace

LensletGrid::LensletGrid(int image_width, int image_height, const GridSpec& spec)
    : spec_(spec), image_w_(image_width), image_h_(image_height) {
  require_lens_types(spec);
  if (!spec.rectilinear()) {
    resolve_general();
    return;
  }
  // Every check happens on the doubles, before any conversion to int: a
  // pitch or origin beyond the image would overflow it (3e9, 1e300).
  std::string mi = "--mi " + fmt_exact(spec.pitch_x);
  if (spec.pitch_y != spec.pitch_x) mi.append("x").append(fmt_exact(spec.pitch_y));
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
  if (spec.grid_rows > 0) rows_ = std::min(rows_, spec.grid_rows);
  if (spec.grid_cols > 0) cols_ = std::min(cols_, spec.grid_cols);
  if (rows_ == 0 || cols_ == 0)
    throw InputError("--mi " + fmt_num(spec.pitch_x) + "x" + fmt_num(spec.pitch_y) +
                     " with --offset " + fmt_num(spec.origin_x) + "," + fmt_num(spec.origin_y) +
                     ": no whole micro image fits in the " + std::to_string(image_width) + "x" +
                     std::to_string(image_height) +
                     " image; the pitch plus origin must be at most the image size");
}

void LensletGrid::resolve_general() {
  const GridSpec& s = spec_;
  const std::string size = std::to_string(image_w_) + "x" + std::to_string(image_h_);
  const std::string mi = "--mi " + fmt_exact(s.pitch_x) + "x" + fmt_exact(s.pitch_y);
  if (!(std::isfinite(s.rotation) && s.rotation >= -45 && s.rotation <= 45))
    throw InputError("--rotation " + fmt_exact(s.rotation) +
                     ": the grid rotation must be -45..45 degrees (a lattice turned by about 90 "
                     "degrees is a rectangular one with its pitches swapped, or a hexagonal one "
                     "with the other stagger)");
  if (!(s.pitch_x >= 1 && s.pitch_x <= image_w_ && s.pitch_y >= 1 && s.pitch_y <= image_h_))
    throw InputError(mi + ": the micro-image pitch must be 1.." + std::to_string(image_w_) +
                     " x 1.." + std::to_string(image_h_) + " pixels (at most the " + size +
                     " image)");
  // The origin may lie left of or above the image: with even lines shifted, or
  // turned, MI (0, 0)'s lattice point is not its block's corner.
  const double reach = 2.0 * std::max(image_w_, image_h_);
  if (!(std::isfinite(s.origin_x) && std::isfinite(s.origin_y) && std::fabs(s.origin_x) <= reach &&
        std::fabs(s.origin_y) <= reach))
    throw InputError("--offset " + fmt_exact(s.origin_x) + "," + fmt_exact(s.origin_y) +
                     ": the grid origin must lie within " + fmt_num(reach) + " pixels of the " +
                     size + " image");
  mi_block_size(s, mi_w_, mi_h_);
  if (mi_w_ > image_w_ || mi_h_ > image_h_)
    throw InputError(mi + ": a " + std::to_string(mi_w_) + "x" + std::to_string(mi_h_) +
                     " micro image does not fit in the " + size + " image");
  // The rectangle of indices of the largest area whose MIs all fit (1.2).
  std::vector<int> n;
  const int max_lines = image_w_ + image_h_ + 2;  // beyond any grid with pitch >= 1
  const int most_rows = s.grid_rows > 0 ? s.grid_rows : max_lines;
  const int most_cols = s.grid_cols > 0 ? s.grid_cols : max_lines;
  for (int i = 0; i < most_rows; ++i) {
    const int k = fitting_run(i, most_cols);
    if (k == 0) break;
    n.push_back(k);
  }
  long best = 0;
  int least = std::numeric_limits<int>::max();
  for (size_t r = 1; r <= n.size(); ++r) {
    least = std::min(least, n[r - 1]);
    if (long(r) * least >= best) {
      best = long(r) * least;
      rows_ = int(r);
      cols_ = least;
    }
  }
  if (rows_ == 0 || cols_ == 0)
    throw InputError(mi + " with --offset " + fmt_num(s.origin_x) + "," + fmt_num(s.origin_y) +
                     ", " + grid_words(s) + ", rotation " + fmt_num(s.rotation) +
                     ": no whole micro image fits in the " + size + " image");
}

// The first k in 0 .. limit - 1 with !fits(i, k), else limit: the scan
// k = 0, 1, ... done by binary search. Within one parity of k the lattice
// point moves along a straight line (turned by at most 45 degrees, the
// stagger's shift the same), and each coordinate's nearest integer with it
// monotonically, so the k of a parity that fit are an interval; it starts at
// the parity's first k when that fits. A TLCT file of pitch 2 on a 640x47979
// image (12 candidate grids of 7.7 million MIs) took 12 s to read under ASan
// with the scan, 0.9 s with the search.
int LensletGrid::fitting_run(int i, int limit) const {
  int first = limit;
  for (int p = 0; p < 2 && p < limit; ++p) {
    const int count = (limit - p + 1) / 2;  // the k = p + 2m below limit
    if (!fits(i, p)) {
      first = std::min(first, p);
      continue;
    }
    int lo = 0, hi = count;  // fits at lo; hi: the first that does not, or count
    while (hi - lo > 1) {
      const int mid = lo + (hi - lo) / 2;
      (fits(i, p + 2 * mid) ? lo : hi) = mid;
    }
    if (hi < count) first = std::min(first, p + 2 * hi);
  }
  return first;
}

bool LensletGrid::fits(int i, int j) const {
  // mi_left(i, j) and mi_top(i, j) of a general grid, from one lattice point.
  const PointD l = lattice_point(i, j);
  const int x = int(std::floor(l.x + 0.5)), y = int(std::floor(l.y + 0.5));
  return x >= 0 && y >= 0 && long(x) + mi_w_ <= image_w_ && long(y) + mi_h_ <= image_h_;
}

int LensletGrid::shifted(int line) const {
  if (!spec_.hexagonal()) return 0;
  return (line % 2 != 0) == spec_.shift_odd ? 1 : 0;
}

PointD lattice_point(const GridSpec& s, int i, int j) {
  double ax = j * s.pitch_x, ay = i * s.pitch_y;
  if (s.hexagonal()) {
    const int line = s.stagger == Stagger::Rows ? i : j;
    const int shifted = (line % 2 != 0) == s.shift_odd ? 1 : 0;
    if (s.stagger == Stagger::Rows)
      ax += shifted * s.pitch_x / 2;
    else
      ay += shifted * s.pitch_y / 2;
  }
  if (s.rotation == 0) return {s.origin_x + ax, s.origin_y + ay};
  const double t = s.rotation * std::numbers::pi / 180.0, c = std::cos(t), n = std::sin(t);
  return {s.origin_x + c * ax - n * ay, s.origin_y + n * ax + c * ay};
}

void mi_block_size(const GridSpec& s, int& w, int& h) {
  if (s.hexagonal()) {
    w = h = int(std::floor(s.stagger == Stagger::Rows ? s.pitch_x : s.pitch_y));
  } else {
    w = int(std::floor(s.pitch_x));
    h = int(std::floor(s.pitch_y));
  }
}

PointD LensletGrid::lattice_point(int i, int j) const {
  return lf::lattice_point(spec_, i, j);
}

int LensletGrid::mi_left(int i, int j) const {
  if (rectilinear()) return mi_left(j);
  return int(std::floor(lattice_point(i, j).x + 0.5));
}

int LensletGrid::mi_top(int i, int j) const {
  if (rectilinear()) return mi_top(i);
  return int(std::floor(lattice_point(i, j).y + 0.5));
}

PointD LensletGrid::mi_centre(int i, int j) const {
  const PointD l = lattice_point(i, j);
  // The lens spans its pitch (rectangular) or its diameter D (hexagonal).
  const double d = spec_.stagger == Stagger::Rows ? spec_.pitch_x : spec_.pitch_y;
  const double ex = spec_.hexagonal() ? d : spec_.pitch_x;
  const double ey = spec_.hexagonal() ? d : spec_.pitch_y;
  return {l.x + (ex - 1) / 2, l.y + (ey - 1) / 2};
}

int LensletGrid::lens_type(int i, int j) const {
  const GridSpec& s = spec_;
  if (s.lens_types != 3) return 0;
  if (!s.hexagonal()) return s.first_types[(i + j) % 3];
  const bool rows = s.stagger == Stagger::Rows;
  const int along = rows ? j : i, across = rows ? i : j;
  // Half a pitch right (down) per line advances the pattern by 2, left (up) by 1.
  const int q = shifted(0) == 0 ? 2 : 1;
  const int a = shifted(across) == shifted(0) ? 0 : q;
  return s.first_types[(along + a) % 3];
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
