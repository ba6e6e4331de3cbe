#include "viewer/depth_map.hpp"

#include <tbb/task_group.h>

#include <algorithm>

#include "lfview/render/disparity_cache.hpp"
#include "lfview/render/disparity_io.hpp"

namespace lfapp {

std::shared_ptr<const lf::DisparityMap> estimate_for_view(
    const lf::LightField& lf, const lf::RenderSettings& s, const CancelToken& cancel,
    const std::function<void(float)>& progress) {
  lf::EstimateHooks hooks;
  hooks.progress = [&](double p) { progress(float(p)); };
  hooks.cancel = cancel.flag();
  std::shared_ptr<const lf::DisparityMap> map;
  tbb::task_group_context isolated(tbb::task_group_context::isolated);
  tbb::task_group group(isolated);
  for (;;) {
    try {
      group.run_and_wait([&] {
        map = lf::shared_disparity_cache().get(lf, lf::disparity_params(s), false, hooks);
      });
      return map;
    } catch (const lf::EstimationCancelled&) {
      // Ours, or another caller's estimate of the same key that we waited for: then try again.
      if (cancel.cancelled()) return nullptr;
    }
  }
}

DepthImage depth_image(const lf::DisparityMap& map) {
  DepthImage d;
  d.k = map.k;
  d.colour = lf::ImageF(map.cols, map.rows, 3);
  if (map.k.empty()) return d;
  d.k_min = *std::min_element(map.k.begin(), map.k.end());
  d.k_max = *std::max_element(map.k.begin(), map.k.end());
  const double span = std::max(1, d.k_max - d.k_min);
  for (int i = 0; i < map.rows; ++i)
    for (int j = 0; j < map.cols; ++j) {
      double rgb[3];
      lf::disparity_colour((map.at(i, j) - d.k_min) / span, rgb);
      for (int c = 0; c < 3; ++c) d.colour.at(j, i, c) = float(rgb[c]);
    }
  return d;
}

DepthImage confidence_image(const lf::DisparityMap& map) {
  DepthImage d;
  d.k = map.k;
  d.confidence = true;
  d.colour = lf::ImageF(map.cols, map.rows, 3);
  if (map.confidence.size() != map.k.size()) return d;  // zero-filled: black
  for (int i = 0; i < map.rows; ++i)
    for (int j = 0; j < map.cols; ++j)
      for (int c = 0; c < 3; ++c)
        d.colour.at(j, i, c) = float(map.confidence[size_t(i) * map.cols + j]);
  return d;
}

}  // namespace lfapp
