#pragma once
// Typed access to an Image's native samples for the fast paths: the kernels
// are templates over the sample type, dispatched once per call.
#include <cstdint>

#include "lfview/image/image.hpp"

namespace lf::detail {

template <class T>
constexpr float kUnit = sizeof(T) == 2 ? 1.f / 65535.f : 1.f / 255.f;

// Calls f(const T* samples) with T = uint8_t or uint16_t.
template <class F>
decltype(auto) with_samples(const Image& image, F&& f) {
  if (image.bits() == 16) return f(image.data16());
  return f(image.data8());
}

// Calls f(std::integral_constant<int, C>) for C = 1..4, so the innermost loops
// over channels have a compile-time trip count.
template <class F>
decltype(auto) with_channels(int channels, F&& f) {
  switch (channels) {
    case 1:
      return f(std::integral_constant<int, 1>{});
    case 2:
      return f(std::integral_constant<int, 2>{});
    case 3:
      return f(std::integral_constant<int, 3>{});
    default:
      return f(std::integral_constant<int, 4>{});
  }
}

// Asks the caches for a block of `rows` rows of `samples` samples each (an MI's
// patch or window, a disparity candidate's block): its rows lie a whole image
// row apart, which the hardware prefetchers do not follow from one MI to the
// next. Called for the next MI while one is worked on (thesis size: DM 1.3x,
// hexagonal DB 1.06x faster; the rectangular DB measured no faster with it),
// and for a candidate block before its sum (estimation 1.07-1.1x).
template <class T>
inline void prefetch_block(const T* top_left, size_t stride, int rows, int samples) {
  constexpr size_t kLine = 64;
  const size_t bytes = size_t(samples) * sizeof(T);
  for (int r = 0; r < rows; ++r) {
    const char* p = reinterpret_cast<const char*>(top_left + size_t(r) * stride);
    for (size_t b = 0; b < bytes + kLine - 1; b += kLine) __builtin_prefetch(p + b);
  }
}

}  // namespace lf::detail
