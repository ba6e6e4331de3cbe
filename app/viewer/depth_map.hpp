#pragma once
// The disparity map K (spec section 5) as the viewer shows it: colour-mapped,
// one pixel per micro image, with the range for the legend.
#include <functional>
#include <string>
#include <vector>

#include "lfview/algorithms.hpp"
#include "viewer/render_worker.hpp"

namespace lfapp {

struct DepthImage {
  lf::ImageF colour;   // cols x rows, RGB
  std::vector<int> k;  // row-major K values
  int k_min = 0, k_max = 0;
};

// Whether this build has the disparity estimator (issue 3).
bool depth_available();

// Estimates K with the settings' block, alpha and PoV and colour-maps it.
// `progress` gets 0..1. Throws lf::InputError (also when not available).
DepthImage compute_depth(const lf::LightField& lf, const lf::RenderSettings& s, const CancelToken& cancel,
                         const std::function<void(float)>& progress);

// The colour map of the depth view: dark blue (far, small K) to yellow (near).
void depth_colour(double t, float rgb[3]);

}  // namespace lfapp
