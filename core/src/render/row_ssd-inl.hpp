// The exact SSD of one block row, shared by the rectangular and the
// hexagonal estimators' fast paths. A Highway per-target header: the
// hexagonal estimator (compiled once per SIMD target through foreach_target)
// includes it in every target's pass, so each target auto-vectorises it;
// disparity_fast.cpp (compiled once) includes it for its static target.
// Include after <hwy/highway.h>.
#if defined(LFVIEW_RENDER_ROW_SSD_INL_H_) == defined(HWY_TARGET_TOGGLE)
#ifdef LFVIEW_RENDER_ROW_SSD_INL_H_
#undef LFVIEW_RENDER_ROW_SSD_INL_H_
#else
#define LFVIEW_RENDER_ROW_SSD_INL_H_
#endif

#include <cstdint>

HWY_BEFORE_NAMESPACE();
namespace lf::HWY_NAMESPACE {

// Exact SSD of one block row of B pixels over the colour channels (Cc of C),
// native samples: 8-bit rows sum in 32 bits while that cannot overflow
// (B * C <= 32768: at most 32768 * 255^2 < 2^31), everything else in 64.
template <class T, int C, int Cc>
inline int64_t row_ssd(const T* a, const T* b, int B) {
  if (sizeof(T) == 1 && B * C <= 32768) {
    int32_t acc = 0;
    if constexpr (C == Cc) {
      for (int k = 0; k < B * C; ++k) {
        const int32_t d = int32_t(a[k]) - int32_t(b[k]);
        acc += d * d;
      }
    } else {
      for (int v = 0; v < B; ++v)
        for (int ch = 0; ch < Cc; ++ch) {
          const int32_t d = int32_t(a[v * C + ch]) - int32_t(b[v * C + ch]);
          acc += d * d;
        }
    }
    return acc;
  } else {
    int64_t acc = 0;
    for (int v = 0; v < B; ++v)
      for (int ch = 0; ch < Cc; ++ch) {
        const int64_t d = int64_t(a[v * C + ch]) - int64_t(b[v * C + ch]);
        acc += d * d;
      }
    return acc;
  }
}

}  // namespace lf::HWY_NAMESPACE
HWY_AFTER_NAMESPACE();

#endif  // LFVIEW_RENDER_ROW_SSD_INL_H_ toggle
