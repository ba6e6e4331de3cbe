#pragma once
// The all-in-focus renderers DM and DB (spec sections 6-7): a patch size per
// micro image from a disparity map, patches resized to a common size by
// bilinear interpolation and tiled (DM) or blended with Gaussian windows (DB).
// Fast implementations here, references in lfview/reference.hpp.
#include <vector>

#include "lfview/render/disparity.hpp"
#include "lfview/render/render.hpp"

namespace lf {

constexpr double kDefaultWsp = 2.0;  // the thesis's SSPB-vs-DB setting

// A rectangle of micro images whose cells alone are rendered
// (docs/subpixel-rendering.md section 2); rows == 0: the whole grid.
struct CellRegion {
  int row = 0, col = 0, rows = 0, cols = 0;
  bool whole() const { return rows == 0; }
  bool operator==(const CellRegion&) const = default;
};

struct DmParams {
  ViewParams view;
  bool subpixel = false;  // patches of the map's sub-pixel K (docs/subpixel-rendering.md)
  CellRegion region;
};

struct DbParams {
  ViewParams view;
  double wsp = kDefaultWsp;  // window size percentage, a factor >= 1
  double sigma_x = kDefaultSigma, sigma_y = kDefaultSigma;
  bool subpixel = false;  // windows of the map's sub-pixel K (docs/subpixel-rendering.md)
  CellRegion region;
};

// Per-MI sizes resolved from a map, shared by the fast and reference paths.
// Throws InputError when the map does not match the grid or a patch or
// window would leave its micro image (naming the MI, its K and the PoV).
struct DmLayout {
  int M = 1;               // output cell size: max P
  std::vector<int> patch;  // P(i, j) = max(1, K), row-major
};
DmLayout dm_layout(const LensletGrid& grid, const DisparityMap& k, const DmParams& p);

struct DbLayout {
  int M = 1;                // output cell size: max odd P
  int S = 1;                // output window size: M * WSP rounded down to odd, >= M
  std::vector<int> patch;   // odd P(i, j)
  std::vector<int> window;  // Wn(i, j)
};
// Throws InputError for a WSP outside 1..64 or a sigma that is not > 0.
void validate(const DbParams& p);
DbLayout db_layout(const LensletGrid& grid, const DisparityMap& k, const DbParams& p);

// The region's cells, resolved: the whole grid when p.whole(); InputError
// naming --region and the grid when it does not lie inside.
CellRegion resolve(const LensletGrid& grid, const CellRegion& region);

// --subpixel on needs a map with sub-pixel K (the robust estimator's):
// InputError naming --subpixel when `has_subpixel` is false.
void require_subpixel_map(bool has_subpixel);

// Sub-pixel patch sizes Ps = max(1, Ks) of a map (docs/subpixel-rendering.md
// section 1): InputError naming --subpixel when the map has no Ks, or a patch
// that leaves its MI (naming the MI, its Ks and the PoV).
std::vector<double> subpixel_patches(const LensletGrid& grid, const DisparityMap& k,
                                     const ViewParams& view);

// Source coordinate of output pixel x when an n-pixel line is resized to m
// pixels with pixel-centre alignment: (x + 0.5) * n / m - 0.5, clamped to
// [0, n - 1] (OpenCV's INTER_LINEAR).
double resize_source(int x, int n, int m);

// Fast, multi-threaded. Output rows*M x cols*M (the region's rows and cols
// with one), float in [0, 1].
ImageF render_dm(const LightField& lf, const DisparityMap& k, const DmParams& p);
ImageF render_db(const LightField& lf, const DisparityMap& k, const DbParams& p);
// Straight into the caller's storage (render_target.hpp; of the rendering's size).
void render_dm(const LightField& lf, const DisparityMap& k, const DmParams& p,
               const RenderTarget& target);
void render_db(const LightField& lf, const DisparityMap& k, const DbParams& p,
               const RenderTarget& target);

}  // namespace lf
