// A resize along one row through sample indices, shared by the rectangular
// (all_in_focus.cpp) and the hexagonal (hex/hex_fast.cpp) DM and DB. A
// Highway per-target header: both files are compiled once per SIMD target
// (foreach_target) and include it in every target's pass. Include after
// <hwy/highway.h>.
#if defined(LFVIEW_RENDER_GATHER_LERP_INL_H_) == defined(HWY_TARGET_TOGGLE)
#ifdef LFVIEW_RENDER_GATHER_LERP_INL_H_
#undef LFVIEW_RENDER_GATHER_LERP_INL_H_
#else
#define LFVIEW_RENDER_GATHER_LERP_INL_H_
#endif

#include <cstddef>

HWY_BEFORE_NAMESPACE();
namespace lf::HWY_NAMESPACE {

// out[t] = b[lo[t]] + w[t] * (b[hi[t]] - b[lo[t]]) for t in [begin, end),
// with the target's gathers (GCC does not vectorise the plain loop). Multiply
// and add stay separate (no FMA), so a sample's value is the same in the
// vector body and the scalar tail, on every target.
inline void gather_lerp(const float* HWY_RESTRICT b, const int* HWY_RESTRICT lo,
                        const int* HWY_RESTRICT hi, const float* HWY_RESTRICT w,
                        float* HWY_RESTRICT out, size_t begin, size_t end) {
  namespace hn = hwy::HWY_NAMESPACE;
  const hn::ScalableTag<float> df;
  const hn::RebindToSigned<decltype(df)> di;
  const size_t N = hn::Lanes(df);
  size_t t = begin;
  for (; t + N <= end; t += N) {
    const auto a = hn::GatherIndex(df, b, hn::LoadU(di, lo + t));
    const auto c = hn::GatherIndex(df, b, hn::LoadU(di, hi + t));
    hn::StoreU(hn::Add(a, hn::Mul(hn::LoadU(df, w + t), hn::Sub(c, a))), df, out + t);
  }
  for (; t < end; ++t) {
    const float a = b[lo[t]];
    out[t] = a + w[t] * (b[hi[t]] - a);
  }
}

}  // namespace lf::HWY_NAMESPACE
HWY_AFTER_NAMESPACE();

#endif  // include guard per target
