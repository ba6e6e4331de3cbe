#pragma once
// Rows of a rendering, computed in float, stored into the caller's
// RenderTarget. A kernel asks row(y) for where to compute output row y
// (the float image's own row, or a per-thread scratch row when the target is
// an integer format) and then store(y, row) quantises it there, while it is
// still in cache: no second pass over the image.
#include <algorithm>
#include <stdexcept>
#include <string>
#include <vector>

#include "image/quantize_samples.hpp"
#include "lfview/render/render_target.hpp"

namespace lf::detail {

// A target must be exactly the rendering's size (a programming error otherwise).
inline void require_target(const RenderTarget& t, int width, int height, int channels,
                           const char* algo) {
  if (t.width != width || t.height != height || t.channels != channels || !t.data)
    throw std::invalid_argument(std::string(algo) +
                                ": the render target is not the rendering's size");
}

class RowStore {
 public:
  explicit RowStore(const RenderTarget& t) : t_(t) {}
  const RenderTarget& target() const { return t_; }

  // Row y of an integer target whose samples have type T (that of the light
  // field), or null. A sample copied there unchanged equals quantising its
  // float value (v * kUnit<T> rounds back to v for every v of T, tested), so
  // kernels that only move samples (AV, SSP) copy them straight in.
  template <class T>
  T* native_row(int y) const {
    const PixelFormat native = sizeof(T) == 2 ? PixelFormat::U16 : PixelFormat::U8;
    if (t_.format != native) return nullptr;
    return static_cast<T*>(t_.data) + size_t(y) * t_.row_stride;
  }

  // Row y of an RGBA8 target when the light field has 8-bit samples (which
  // go there unchanged, as in native_row), or null.
  template <class T>
  uint8_t* rgba_row(int y) const {
    if (t_.format != PixelFormat::Rgba8 || sizeof(T) != 1) return nullptr;
    return static_cast<uint8_t*>(t_.data) + size_t(y) * t_.row_stride;
  }

  // Where to compute row y: `scratch` is resized for integer targets.
  LF_ALWAYS_INLINE float* row(int y, std::vector<float>& scratch) const {
    if (t_.format == PixelFormat::Float)
      return static_cast<float*>(t_.data) + size_t(y) * t_.row_stride;
    scratch.resize(size_t(t_.width) * t_.channels);
    return scratch.data();
  }

  // Where to compute rows [y, y + n) at once (a band, row after row): the
  // float image's own rows, or `scratch`. store() each row afterwards.
  LF_ALWAYS_INLINE float* rows(int y, int n, std::vector<float>& scratch) const {
    const size_t row = size_t(t_.width) * t_.channels;
    if (t_.format == PixelFormat::Float && t_.row_stride == row)
      return static_cast<float*>(t_.data) + size_t(y) * row;
    scratch.resize(size_t(n) * row);
    return scratch.data();
  }

  // Columns [x0, x0 + n) of row y, given as floats at `src` (src[0] is column x0).
  LF_ALWAYS_INLINE void store(int y, const float* src, int x0 = 0, int n = -1) const {
    if (n < 0) n = t_.width - x0;
    const int C = t_.channels;
    switch (t_.format) {
      case PixelFormat::Float: {
        float* d = static_cast<float*>(t_.data) + size_t(y) * t_.row_stride + size_t(x0) * C;
        if (d != src) std::copy(src, src + size_t(n) * C, d);  // else computed in place
        return;
      }
      case PixelFormat::U8:
        quantize_samples(
            src, static_cast<uint8_t*>(t_.data) + size_t(y) * t_.row_stride + size_t(x0) * C,
            size_t(n) * C);
        return;
      case PixelFormat::U16:
        quantize_samples(
            src, static_cast<uint16_t*>(t_.data) + size_t(y) * t_.row_stride + size_t(x0) * C,
            size_t(n) * C);
        return;
      case PixelFormat::Rgba8: {
        uint8_t* d = static_cast<uint8_t*>(t_.data) + size_t(y) * t_.row_stride + size_t(x0) * 4;
        for (int x = 0; x < n; ++x) {
          for (int c = 0; c < 3; ++c)
            d[x * 4 + c] = uint8_t(quantize_scaled(src[x * C + (C >= 3 ? c : 0)], 255.f));
          d[x * 4 + 3] = 255;
        }
        return;
      }
    }
  }

 private:
  RenderTarget t_;
};

}  // namespace lf::detail
