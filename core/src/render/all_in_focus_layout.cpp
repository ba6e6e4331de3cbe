// Per-MI patch and window sizes of DM and DB (spec sections 6-7), validated
// against the grid, shared by the fast and the reference renderers.
#include <algorithm>
#include <cmath>

#include "lfview/render/all_in_focus.hpp"
#include "lfview/util/error.hpp"
#include "lfview/util/format.hpp"
#include "lfview/util/numbers.hpp"

namespace lf {
namespace {

void require_map_matches(const LensletGrid& grid, const DisparityMap& k) {
  if (k.rows != grid.rows() || k.cols != grid.cols() || k.k.size() != size_t(k.rows) * k.cols)
    throw InputError("the disparity map is " + std::to_string(k.rows) + "x" +
                     std::to_string(k.cols) + " (rows x cols) but the grid has " +
                     std::to_string(grid.rows()) + "x" + std::to_string(grid.cols()) +
                     " micro images; it must match the grid");
}

bool patch_fits(const LensletGrid& grid, const ViewParams& view, int n) {
  const BlockOrigin o = block_origin(grid, view, n);
  return o.row >= 0 && o.col >= 0 && o.row + n <= grid.mi_height() && o.col + n <= grid.mi_width();
}

[[noreturn]] void patch_leaves(const LensletGrid& grid, const ViewParams& view, int i, int j, int k,
                               int n, int largest, const char* what) {
  throw InputError("micro image (" + std::to_string(i) + ", " + std::to_string(j) + ") has K " +
                   std::to_string(k) + ": its " + std::to_string(n) + "x" + std::to_string(n) +
                   " " + what + " at --pov " + std::to_string(view.pov_row) + "," +
                   std::to_string(view.pov_col) + " leaves the " + std::to_string(grid.mi_width()) +
                   "x" + std::to_string(grid.mi_height()) +
                   " micro image; the largest that fits there is " + std::to_string(largest));
}

void require_nonnegative(int i, int j, int k) {
  if (k < 0)
    throw InputError("micro image (" + std::to_string(i) + ", " + std::to_string(j) + ") has K " +
                     std::to_string(k) + ": patch sizes must be >= 0");
}

}  // namespace

CellRegion resolve(const LensletGrid& grid, const CellRegion& r) {
  if (r.whole()) return {0, 0, grid.rows(), grid.cols()};
  if (r.rows < 1 || r.cols < 1 || r.row < 0 || r.col < 0 || r.row + r.rows > grid.rows() ||
      r.col + r.cols > grid.cols())
    throw InputError("--region " + std::to_string(r.row) + "," + std::to_string(r.col) + "," +
                     std::to_string(r.rows) + "," + std::to_string(r.cols) +
                     ": the HxW micro images from MI (R, C) must lie inside the " +
                     std::to_string(grid.rows()) + "x" + std::to_string(grid.cols()) +
                     " grid (rows x cols), H and W >= 1");
  return r;
}

void require_subpixel_map(bool map_has_subpixel) {
  if (!map_has_subpixel)
    throw InputError(
        "--subpixel on needs a map with sub-pixel patch sizes, which the robust estimator gives "
        "(--method robust); the thesis's map and --kmap files have whole K only");
}

std::vector<double> subpixel_patches(const LensletGrid& grid, const DisparityMap& k,
                                     const ViewParams& view) {
  require_map_matches(grid, k);
  require_subpixel_map(k.subpixel.size() == k.k.size());
  const double yc = grid.center_row() + view.pov_row, xc = grid.center_col() + view.pov_col;
  std::vector<double> ps(k.k.size());
  for (int i = 0; i < k.rows; ++i)
    for (int j = 0; j < k.cols; ++j) {
      const double s = std::max(1.0, k.subpixel[size_t(i) * k.cols + j]);
      // The patch [c - Ps/2, c + Ps/2] inside the MI's pixel area [-0.5, n - 0.5].
      if (yc - s / 2 < -0.5 || yc + s / 2 > grid.mi_height() - 0.5 || xc - s / 2 < -0.5 ||
          xc + s / 2 > grid.mi_width() - 0.5)
        throw InputError("micro image (" + std::to_string(i) + ", " + std::to_string(j) +
                         ") has sub-pixel K " + fmt_num(s) + ": its patch at --pov " +
                         std::to_string(view.pov_row) + "," + std::to_string(view.pov_col) +
                         " leaves the " + std::to_string(grid.mi_width()) + "x" +
                         std::to_string(grid.mi_height()) + " micro image");
      ps[size_t(i) * k.cols + j] = s;
    }
  return ps;
}

double resize_source(int x, int n, int m) {
  const double s = (x + 0.5) * double(n) / double(m) - 0.5;
  return std::clamp(s, 0.0, double(n - 1));
}

DmLayout dm_layout(const LensletGrid& grid, const DisparityMap& k, const DmParams& p) {
  require_map_matches(grid, k);
  int largest = std::min(grid.mi_width(), grid.mi_height());
  while (largest > 0 && !patch_fits(grid, p.view, largest)) --largest;
  DmLayout L;
  L.patch.resize(k.k.size());
  for (int i = 0; i < k.rows; ++i)
    for (int j = 0; j < k.cols; ++j) {
      const int K = k.at(i, j);
      require_nonnegative(i, j, K);
      const int P = std::max(1, K);
      if (P > largest) patch_leaves(grid, p.view, i, j, K, P, largest, "patch");
      L.patch[size_t(i) * k.cols + j] = P;
      L.M = std::max(L.M, P);
    }
  return L;
}

void validate(const DbParams& p) {
  // WSP above 64 only magnifies windows far beyond the output: refused so the
  // output window stays a sane size (the thesis uses 1.16 .. 2).
  if (!std::isfinite(p.wsp) || p.wsp < 1 || p.wsp > 64)
    throw InputError("--wsp " + fmt_exact(p.wsp) +
                     ": the window size percentage must be a factor 1..64 (default 2)");
  for (auto [name, s] : {std::pair{"--sigma-x", p.sigma_x}, std::pair{"--sigma-y", p.sigma_y}})
    if (!(s > 0) || !std::isfinite(s))
      throw InputError(std::string(name) + " " + fmt_exact(s) +
                       ": sigma must be a finite number > 0 (default 8)");
}

DbLayout db_layout(const LensletGrid& grid, const DisparityMap& k, const DbParams& p) {
  validate(p);
  require_map_matches(grid, k);
  const int fit = largest_odd_block(grid, p.view);
  DbLayout L;
  L.patch.resize(k.k.size());
  L.window.resize(k.k.size());
  for (int i = 0; i < k.rows; ++i)
    for (int j = 0; j < k.cols; ++j) {
      const int K = k.at(i, j);
      require_nonnegative(i, j, K);
      int P = std::max(1, K);
      if (P % 2 == 0) ++P;
      if (P > fit) patch_leaves(grid, p.view, i, j, K, P, fit, "odd patch");
      const int W = std::clamp(floor_to_odd(P * p.wsp), P, fit);
      L.patch[size_t(i) * k.cols + j] = P;
      L.window[size_t(i) * k.cols + j] = W;
      L.M = std::max(L.M, P);
    }
  L.S = std::max(L.M, floor_to_odd(L.M * p.wsp));
  return L;
}

}  // namespace lf
