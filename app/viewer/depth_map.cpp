#include "viewer/depth_map.hpp"

#include <algorithm>
#include <cmath>

#include "lfview/error.hpp"

namespace lfapp {

bool depth_available() { return false; }

DepthImage compute_depth(const lf::LightField&, const lf::RenderSettings&, const CancelToken&,
                         const std::function<void(float)>&) {
  throw lf::InputError("disparity estimation is not in this build yet (it comes with DM and DB)");
}

void depth_colour(double t, float rgb[3]) {
  // A viridis-like ramp: perceptually ordered, readable in grey scale too.
  static const float stops[5][3] = {
      {0.267f, 0.005f, 0.329f}, {0.230f, 0.322f, 0.546f}, {0.128f, 0.567f, 0.551f},
      {0.369f, 0.789f, 0.383f}, {0.993f, 0.906f, 0.144f}};
  t = std::clamp(t, 0.0, 1.0) * 4;
  const int i = std::min(3, int(std::floor(t)));
  const float f = float(t - i);
  for (int c = 0; c < 3; ++c) rgb[c] = stops[i][c] + (stops[i + 1][c] - stops[i][c]) * f;
}

}  // namespace lfapp
