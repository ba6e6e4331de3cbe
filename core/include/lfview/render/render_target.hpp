#pragma once
// Where a fast renderer writes: the storage the caller needs, so that no
// float image is made and then quantised in a second pass. Float (ImageF),
// 8/16-bit samples (Image, for files) or opaque RGBA8 (the viewer's texture;
// grey becomes grey RGB). The integer outputs are exactly lf::quantize of
// the float rendering (tests hold them together).
#include <cstddef>
#include <cstdint>

#include "lfview/image/image.hpp"

namespace lf {

enum class PixelFormat { Float, U8, U16, Rgba8 };

struct RenderTarget {
  PixelFormat format = PixelFormat::Float;
  int width = 0, height = 0;
  int channels = 0;       // of the rendering (Rgba8 storage has 4 regardless)
  void* data = nullptr;   // row 0, rows top-down
  size_t row_stride = 0;  // in storage elements (float, uint8_t or uint16_t)
};

RenderTarget target_of(ImageF& image);
RenderTarget target_of(Image& image);  // U8 or U16 by the image's depth
// Opaque RGBA8, `row_stride` bytes per row (>= 4 * width).
RenderTarget rgba8_target(uint8_t* data, int width, int height, int channels, size_t row_stride);

}  // namespace lf
