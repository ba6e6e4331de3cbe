#include "lfview/image/resize.hpp"

#include <stb/stb_image_resize.h>

#include <cmath>

#include "lfview/util/error.hpp"

namespace lf {

ImageF resize(const ImageF& image, int width, int height) {
  if (width < 1 || height < 1) throw InputError("resize: the target size must be at least 1x1");
  if (width == image.width && height == image.height) return image;
  ImageF out(width, height, image.channels);
  const int ok = stbir_resize_float_generic(image.pixels.data(), image.width, image.height, 0,
                                            out.pixels.data(), width, height, 0, image.channels,
                                            STBIR_ALPHA_CHANNEL_NONE, 0, STBIR_EDGE_CLAMP,
                                            STBIR_FILTER_DEFAULT, STBIR_COLORSPACE_LINEAR, nullptr);
  if (!ok) throw InputError("resize: stb_image_resize failed");
  return out;
}

ImageF resize_to_height(const ImageF& image, int height) {
  const int width = std::max(1, int(std::lround(double(image.width) * height / image.height)));
  return resize(image, width, height);
}

}  // namespace lf
