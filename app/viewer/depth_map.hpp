#pragma once
// Disparity maps in the viewer: estimated through lf's shared cache (so DM,
// DB and the Depth tab with the same block, alpha and PoV estimate once) with
// progress and cancellation, and drawn colour-mapped, one pixel per MI.
#include <functional>
#include <memory>
#include <vector>

#include "lfview/render/algorithms.hpp"
#include "viewer/render_worker.hpp"

namespace lfapp {

// The map for DM/DB/Depth settings; null when the request was cancelled.
// The estimate runs outside the task's cancellable TBB context, so a cancelled
// render never leaves a half-estimated map in the cache; it stops through
// lf::EstimateHooks instead. Throws lf::InputError.
std::shared_ptr<const lf::DisparityMap> estimate_for_view(
    const lf::LightField& lf, const lf::RenderSettings& s, const CancelToken& cancel,
    const std::function<void(float)>& progress);

struct DepthImage {
  lf::ImageF colour;   // cols x rows, RGB
  std::vector<int> k;  // row-major K values
  int k_min = 0, k_max = 0;
  bool confidence = false;  // a confidence picture: no K legend
};

// Colour-maps K with lf::disparity_colour over the map's own range, as
// `lfview depth` does.
DepthImage depth_image(const lf::DisparityMap& map);

// The robust estimator's per-MI confidence as gray (0 black .. 1 white); all
// black for a map without one (the thesis's method).
DepthImage confidence_image(const lf::DisparityMap& map);

}  // namespace lfapp
