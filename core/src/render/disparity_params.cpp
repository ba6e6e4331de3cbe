// Validation and geometry of disparity estimation (spec section 5), and the
// statistics of a map (thesis appendix B).
#include <algorithm>
#include <cmath>

#include "lfview/render/disparity.hpp"
#include "lfview/util/error.hpp"
#include "lfview/util/format.hpp"

namespace lf {

const std::string& disparity_method_name(DisparityMethod m) {
  static const std::string names[] = {"thesis", "robust"};
  return names[int(m)];
}

DisparityMethod parse_disparity_method(const std::string& name) {
  if (name == "thesis") return DisparityMethod::Thesis;
  if (name == "robust") return DisparityMethod::Robust;
  throw InputError("--method '" + name +
                   "': unknown disparity estimator; valid: thesis (the default), robust");
}

int default_block(const LensletGrid& grid) {
  return std::max(1, floor_to_odd(3.0 * std::min(grid.mi_width(), grid.mi_height()) / 8.0));
}

int default_robust_block(const LensletGrid& grid) {
  return std::max(1, floor_to_odd(std::min(grid.mi_width(), grid.mi_height()) / 6.0));
}

int method_default_block(const LensletGrid& grid, DisparityMethod m) {
  return m == DisparityMethod::Robust ? default_robust_block(grid) : default_block(grid);
}

DisparityParams resolve(const LensletGrid& grid, DisparityParams p) {
  const int limit = std::min(grid.mi_width(), grid.mi_height());
  const int largest_odd = limit % 2 ? limit : limit - 1;
  if (p.block == 0) p.block = method_default_block(grid, p.method);
  const std::string what = "--block " + std::to_string(p.block) + " (disparity block size)";
  if (p.block < 1 || p.block % 2 == 0 || p.block > limit)
    throw InputError(what + ": must be odd, 1.." + std::to_string(largest_odd) + " for " +
                     std::to_string(grid.mi_width()) + "x" + std::to_string(grid.mi_height()) +
                     " micro images (default " + std::to_string(default_block(grid)) + ")");
  require_block_fits(grid, p.view, p.block,
                     "the disparity block, --block " + std::to_string(p.block));
  if (!std::isfinite(p.alpha) || p.alpha < 0)
    throw InputError("--alpha " + fmt_num(p.alpha) +
                     ": must be a finite number >= 0 (default 0.0625)");
  if (p.max_disparity < -1)
    throw InputError("--max-disparity " + std::to_string(p.max_disparity) + ": must be >= 0");
  if (grid.rows() == 1 && grid.cols() == 1)
    throw InputError(
        "disparity estimation needs neighbouring micro images, but the grid has a single one "
        "(1x1); "
        "render DM/DB from a given map with --kmap instead");
  return p;
}

DisparityGeometry disparity_geometry(const LightField& lf, const DisparityParams& p) {
  const LensletGrid& g = lf.grid;
  const int B = p.block, w = g.mi_width(), h = g.mi_height();
  DisparityGeometry geo;
  geo.block = B;
  geo.row = g.center_row() + p.view.pov_row - (B - 1) / 2;
  geo.col = g.center_col() + p.view.pov_col - (B - 1) / 2;
  geo.maxd = std::min({geo.row, geo.col, h - 1 - geo.row, w - 1 - geo.col});
  geo.max_dh = std::max(geo.col, w - B - geo.col);
  geo.max_dv = std::max(geo.row, h - B - geo.row);
  if (p.max_disparity >= 0) {
    geo.max_dh = std::min(geo.max_dh, p.max_disparity);
    geo.max_dv = std::min(geo.max_dv, p.max_disparity);
  }
  const int C = lf.image.channels();
  geo.colour_channels = colour_channels(C);
  return geo;
}

DisparityStats disparity_stats(const DisparityMap& map) {
  DisparityStats s;
  if (map.k.empty()) return s;
  std::vector<int> v = map.k;
  std::sort(v.begin(), v.end());
  const size_t n = v.size();
  s.min = v.front();
  s.max = v.back();
  s.median = n % 2 ? v[n / 2] : 0.5 * (double(v[n / 2 - 1]) + v[n / 2]);
  double sum = 0;
  for (int k : v) sum += k;
  s.mean = sum / double(n);
  double sq = 0;
  for (int k : v) sq += (k - s.mean) * (k - s.mean);
  s.std = std::sqrt(sq / double(n));
  // Mode: the longest run of the sorted values; the first (smallest) wins ties.
  size_t best_run = 0;
  for (size_t a = 0; a < n;) {
    size_t b = a;
    while (b < n && v[b] == v[a]) ++b;
    if (b - a > best_run) {
      best_run = b - a;
      s.mode = v[a];
    }
    a = b;
  }
  return s;
}

}  // namespace lf
