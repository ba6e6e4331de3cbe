// Validation of the texture renderers' parameters (spec sections 2-4).
#include <cmath>

#include "lfview/render/render.hpp"
#include "lfview/util/error.hpp"
#include "lfview/util/format.hpp"
#include "lfview/util/numbers.hpp"

namespace lf {

void validate(const LensletGrid& grid, const AvParams& p) {
  require_block_fits(grid, p.view, 1, "the AV pixel");
}

void validate(const LensletGrid& grid, const SspParams& p) {
  require_block_fits(grid, p.view, p.patch, "--ps " + std::to_string(p.patch) + " (patch size)");
}

int default_window(const LensletGrid& grid, const ViewParams& view, int patch) {
  int w = floor_to_odd(patch * 1.5);
  int fit = largest_odd_block(grid, view);
  if (w > fit) w = fit;
  if (w < patch) w = patch;
  return w;
}

SspbParams resolve(const LensletGrid& grid, SspbParams p) {
  const int limit = std::min(grid.mi_width(), grid.mi_height());
  const std::string ps = "--ps " + std::to_string(p.patch) + " (SSPB patch size)";
  if (p.patch < 1 || p.patch % 2 == 0)
    throw InputError(ps + ": must be odd, 1.." + std::to_string(limit % 2 ? limit : limit - 1));
  require_block_fits(grid, p.view, p.patch, ps);
  if (p.window == 0) p.window = default_window(grid, p.view, p.patch);
  const std::string ws = "--ws " + std::to_string(p.window) + " (window size)";
  if (p.window % 2 == 0 || p.window < p.patch)
    throw InputError(ws + ": must be odd, " + std::to_string(p.patch) + " (the patch size).." +
                     std::to_string(largest_odd_block(grid, p.view)));
  require_block_fits(grid, p.view, p.window, ws);
  for (auto [name, s] : {std::pair{"--sigma-x", p.sigma_x}, std::pair{"--sigma-y", p.sigma_y}})
    if (!(s > 0) || !std::isfinite(s))
      throw InputError(std::string(name) + " " + fmt_exact(s) +
                       ": sigma must be a finite number > 0 (default 8)");
  return p;
}

}  // namespace lf
