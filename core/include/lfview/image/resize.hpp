#pragma once
// Good-quality resizing for presenting renderings (stb_image_resize: Mitchell
// filter when shrinking, Catmull-Rom when enlarging, in linear float).
#include "lfview/image/image.hpp"

namespace lf {

// Resize to exactly width x height.
ImageF resize(const ImageF& image, int width, int height);

// Resize to the given height, keeping the aspect ratio (width rounded).
ImageF resize_to_height(const ImageF& image, int height);

}  // namespace lf
