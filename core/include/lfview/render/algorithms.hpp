#pragma once
// One entry point for every renderer, by name, with all its parameters: what
// the CLI, the viewer, the benchmark and the batch generator call.
#include <memory>
#include <string>
#include <vector>

#include "lfview/render/all_in_focus.hpp"
#include "lfview/render/disparity.hpp"
#include "lfview/render/render.hpp"

namespace lf {

enum class Algorithm { AV, SSP, SSPB, DM, DB };

// "av", "ssp", "sspb", "dm", "db"; parse throws InputError naming the valid ones.
std::string algorithm_name(Algorithm a);
Algorithm parse_algorithm(const std::string& name);
const std::vector<std::string>& algorithm_names();

enum class Implementation { Fast, Reference };

struct RenderSettings {
  Algorithm algorithm = Algorithm::SSPB;
  ViewParams view;
  int patch = 0;                                            // SSP/SSPB; 0 = default_patch()
  int window = 0;                                           // SSPB; 0 = default (eq. 31)
  double sigma_x = kDefaultSigma, sigma_y = kDefaultSigma;  // SSPB, DB
  // Disparity estimation and DM/DB (spec sections 5-7).
  int block = 0;                 // 0 = default (largest odd <= 3 min(w, h) / 8)
  double alpha = kDefaultAlpha;  // regularisation
  double wsp = kDefaultWsp;      // DB window size percentage (a factor >= 1)
  int max_disparity = -1;        // < 0: every candidate (the spec); >= 0 changes the map
  DisparityMethod method = DisparityMethod::Thesis;  // thesis (spec 5) or robust
  // DM/DB (docs/subpixel-rendering.md): patches of the map's sub-pixel K
  // (robust maps only), and the cells to render (whole() = all).
  bool subpixel = false;
  CellRegion region;
  // DM/DB: a given map (e.g. from --kmap), used as it is. Null: estimate it
  // through shared_disparity_cache(), so rendering again with another WSP,
  // sigma or flip never estimates again.
  std::shared_ptr<const DisparityMap> disparity;
  bool operator==(const RenderSettings&) const = default;
};

// The estimation parameters of DM/DB settings (block, alpha, PoV, limit).
DisparityParams disparity_params(const RenderSettings& settings);

// The map DM/DB with these settings render from: the given one, or the
// cached estimate (estimated now if needed).
// `hooks` (fast path) report the estimation's progress.
std::shared_ptr<const DisparityMap> disparity_for(
    const LightField& lf, const RenderSettings& settings,
    Implementation implementation = Implementation::Fast, const EstimateHooks& hooks = {});

// Default patch size when none is given: the largest odd size <= min(w, h)/5
// (13 for the thesis's 74-pixel MIs, 7 for the demo's 37).
int default_patch(const LensletGrid& grid);

// Any renderer's parameters against a grid, without rendering: throws
// InputError (the first problem). A given DM/DB map is checked too, and
// --region and --subpixel (a map with sub-pixel K: given, or robust); whether
// each MI's patch fits an estimated map is checked when rendering.
void validate_settings(const LensletGrid& grid, const RenderSettings& settings);

// Renders with the fast or the reference implementation. The flip is the
// light field's camera's (lf.flip); settings.view.flip is ignored here.
ImageF render(const LightField& lf, const RenderSettings& settings,
              Implementation implementation = Implementation::Fast);

// Width and height of the rendering (DM/DB: estimates the map if needed).
struct RenderSize {
  int width = 0, height = 0;
};
RenderSize render_size(const LightField& lf, const RenderSettings& settings);

// The fast implementation straight into the caller's storage, of
// render_size() (std::invalid_argument otherwise): equal to quantising
// render()'s float result, without making it.
void render_into(const LightField& lf, const RenderSettings& settings, const RenderTarget& target);
// An 8- or 16-bit image (for files), quantised as it is rendered.
Image render_image(const LightField& lf, const RenderSettings& settings, int bits);

}  // namespace lf
