#pragma once
// Comparing a picture with its reference, as the screenshot tests do. The
// tolerance model is OpenImageIO's idiff, in 8-bit steps: a sample may differ
// by `threshold` for free; a small share of pixels may differ more; none may
// differ by more than `ceiling`.
#include <cstddef>
#include <string>

#include "lfview/image/image.hpp"

namespace lf {

struct CompareTolerance {
  double threshold = 1;          // 8-bit steps a sample may differ without counting
  double max_share_over = 2e-4;  // share of pixels allowed over the threshold (0.02%)
  double ceiling = 3;            // no sample may differ by more
};

struct CompareResult {
  bool same_shape = false;  // width, height and channels agree
  bool pass = false;
  size_t pixels = 0, pixels_over = 0;  // pixels with a sample over the threshold
  double share_over = 0;
  // The worst sample: position, channel, both values in 8-bit steps.
  int worst_x = 0, worst_y = 0, worst_channel = 0;
  double worst_actual = 0, worst_reference = 0, worst_difference = 0;
  // One line for a test log: what differed, where and by how much.
  std::string summary() const;
};

CompareResult compare_images(const Image& actual, const Image& reference,
                             const CompareTolerance& tolerance = {});

// A picture of the differences for a failing test: the reference dimmed to a
// quarter, samples within the threshold kept dim, pixels over it in red
// (brighter the larger the difference). Shapes must agree.
Image difference_image(const Image& actual, const Image& reference, double threshold = 1);

}  // namespace lf
