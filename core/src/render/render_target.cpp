#include "lfview/render/render_target.hpp"

namespace lf {

RenderTarget target_of(ImageF& image) {
  return {PixelFormat::Float, image.width,         image.height,
          image.channels,     image.pixels.data(), size_t(image.width) * image.channels};
}

RenderTarget target_of(Image& image) {
  const bool wide = image.bits() == 16;
  return {wide ? PixelFormat::U16 : PixelFormat::U8,
          image.width(),
          image.height(),
          image.channels(),
          wide ? static_cast<void*>(image.data16()) : static_cast<void*>(image.data8()),
          size_t(image.width()) * image.channels()};
}

RenderTarget rgba8_target(uint8_t* data, int width, int height, int channels, size_t row_stride) {
  return {PixelFormat::Rgba8, width, height, channels, data, row_stride};
}

}  // namespace lf
