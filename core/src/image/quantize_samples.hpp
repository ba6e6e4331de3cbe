#pragma once
// The one rounding of float samples to 8/16-bit storage, shared by
// lf::quantize and the renderers that write 8/16-bit or RGBA8 directly, so
// that rendering straight into integers equals quantising the float result.
// Written so that any SIMD target vectorises it (no libm call): forced inline
// so it is compiled with the instruction set of the kernel that calls it.
#include <cstddef>
#include <cstdint>

namespace lf::detail {

#define LF_ALWAYS_INLINE inline __attribute__((always_inline))

// clamp(v, 0, 1) * scale rounded to nearest, ties to even (std::nearbyint in
// the default rounding mode); NaN and +-infinity give 0.
LF_ALWAYS_INLINE float quantize_scaled(float v, float scale) {
  v = (v - v == 0.f) ? v : 0.f;  // not finite -> 0
  v = v < 0.f ? 0.f : v;
  v = v > 1.f ? 1.f : v;
  // Adding and subtracting 2^23 rounds a float in [0, 2^23) to an integer
  // with the current rounding mode (to nearest even), as nearbyint does
  // (exact without -ffast-math, which the project never uses).
  const float magic = 8388608.f;
  return (v * scale + magic) - magic;
}

template <class T>
LF_ALWAYS_INLINE void quantize_samples(const float* src, T* dst, size_t n) {
  constexpr float scale = sizeof(T) == 2 ? 65535.f : 255.f;
  for (size_t i = 0; i < n; ++i) dst[i] = T(quantize_scaled(src[i], scale));
}

}  // namespace lf::detail
