// The row operations of the rectangular (all_in_focus.cpp) and the
// hexagonal (hex/hex_fast.cpp) DM and DB: two MI rows blended into floats
// (blend_rows, through load_as_float), and a resize along one row through
// sample indices (gather_lerp). A Highway per-target header: both files are compiled once
// per SIMD target (foreach_target) and include it in every target's pass.
// Include after <hwy/highway.h>.
#if defined(LFVIEW_RENDER_ROW_LERP_INL_H_) == defined(HWY_TARGET_TOGGLE)
#ifdef LFVIEW_RENDER_ROW_LERP_INL_H_
#undef LFVIEW_RENDER_ROW_LERP_INL_H_
#else
#define LFVIEW_RENDER_ROW_LERP_INL_H_
#endif

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <type_traits>

HWY_BEFORE_NAMESPACE();
namespace lf::HWY_NAMESPACE {

// Lanes(df) samples at p (8 or 16 bit, or float) as floats.
template <class DF, class T>
HWY_INLINE decltype(hwy::HWY_NAMESPACE::Zero(DF())) load_as_float(DF df, const T* HWY_RESTRICT p) {
  namespace hn = hwy::HWY_NAMESPACE;
  if constexpr (std::is_same_v<T, float>) {
    return hn::LoadU(df, p);
  } else {
    const hn::Rebind<T, DF> ds;
    const hn::Rebind<int32_t, DF> di;
    return hn::ConvertTo(df, hn::PromoteTo(di, hn::LoadU(ds, p)));
  }
}

// Floats of room a row buffer needs past its samples: blend_rows may write
// one vector beyond q1, gather_lerp loads two vectors from any sample.
constexpr size_t kRowRoom =
    2 * hwy::HWY_NAMESPACE::MaxLanes(hwy::HWY_NAMESPACE::ScalableTag<float>());

// f[q] = (a[q] + t (b[q] - a[q])) unit for q in [q0, q1): two MI rows of
// samples blended in float (a == b, t == 0 converts one row). Whole vectors
// while the reads stay before `end` (the image's end), so f needs a vector
// of room past q1; the scalar tail only at the image's last samples. Multiply
// and add separate, as in gather_lerp; unit 1 multiplies exactly.
template <class T>
inline void blend_rows(const T* HWY_RESTRICT a, const T* HWY_RESTRICT b, float t, float unit,
                       float* HWY_RESTRICT f, int q0, int q1, const T* end) {
  namespace hn = hwy::HWY_NAMESPACE;
  const hn::ScalableTag<float> df;
  const int N = int(hn::Lanes(df));
  const auto vt = hn::Set(df, t), vu = hn::Set(df, unit);
  int q = q0;
  for (; q < q1 && a + q + N <= end && b + q + N <= end; q += N) {
    const auto va = load_as_float(df, a + q), vb = load_as_float(df, b + q);
    hn::StoreU(hn::Mul(hn::Add(va, hn::Mul(vt, hn::Sub(vb, va))), vu), df, f + q);
  }
  for (; q < q1; ++q) f[q] = (a[q] + t * (float(b[q]) - a[q])) * unit;
}

// The table lookup of 2N lanes (t0 then t1) at `index`, each in 0 .. 2N-1:
// one instruction on AVX-512, two lookups and a select elsewhere.
template <class DF, class VF, class VI>
HWY_INLINE VF two_table_lookup(DF df, VF t0, VF t1, VI index) {
#if HWY_TARGET <= HWY_AVX3
  (void)df;
  return VF{_mm512_permutex2var_ps(t0.raw, index.raw, t1.raw)};
#else
  namespace hn = hwy::HWY_NAMESPACE;
  const hn::RebindToSigned<DF> di;
  const int N = int(hn::Lanes(df));
  const auto within = hn::IndicesFromVec(df, hn::And(index, hn::Set(di, N - 1)));
  return hn::IfThenElse(hn::RebindMask(df, hn::Lt(index, hn::Set(di, N))),
                        hn::TableLookupLanes(t0, within), hn::TableLookupLanes(t1, within));
#endif
}

// out[t] = b[lo[t]] + w[t] * (b[hi[t]] - b[lo[t]]) for t in [begin, end),
// `readable` the floats that may be read from b. Multiply and add stay
// separate (no FMA), so a sample's value is the same in the vector body and
// the scalar tail, on every target. A vector of N outputs whose indices all
// lie within 2N consecutive floats (any resize that does not shrink a row by
// more than about 2: every DM and DB resize) reads them with register table
// lookups from two loads; other vectors use the target's gathers (which were
// half of DM's and DB's time at thesis size on the AMD EPYC the bench runs on).
inline void gather_lerp(const float* HWY_RESTRICT b, size_t readable, const int* HWY_RESTRICT lo,
                        const int* HWY_RESTRICT hi, const float* HWY_RESTRICT w,
                        float* HWY_RESTRICT out, size_t begin, size_t end) {
  namespace hn = hwy::HWY_NAMESPACE;
  const hn::ScalableTag<float> df;
  const hn::RebindToSigned<decltype(df)> di;
  const size_t N = hn::Lanes(df);
  // Index bits that must be clear for an offset in 0 .. 2N-1 (N a power of two).
  const auto outside = hn::Set(di, ~int(2 * N - 1));
  const long last_base = long(readable) - long(2 * N);
  size_t t = begin;
  for (; t + N <= end; t += N) {
    const auto ilo = hn::LoadU(di, lo + t), ihi = hn::LoadU(di, hi + t);
    // The indices move monotonically with the pixel, the channels within 3
    // of it, so the lowest index is within 3 of the first or the last lane's.
    const long base = std::min(std::max(0L, long(std::min(lo[t], lo[t + N - 1])) - 3), last_base);
    if (base >= 0) {
      const auto vb = hn::Set(di, int(base));
      const auto rlo = hn::Sub(ilo, vb), rhi = hn::Sub(ihi, vb);
      if (hn::AllTrue(di, hn::Eq(hn::And(hn::Or(rlo, rhi), outside), hn::Zero(di)))) {
        const auto t0 = hn::LoadU(df, b + base), t1 = hn::LoadU(df, b + base + N);
        const auto a = two_table_lookup(df, t0, t1, rlo), c = two_table_lookup(df, t0, t1, rhi);
        hn::StoreU(hn::Add(a, hn::Mul(hn::LoadU(df, w + t), hn::Sub(c, a))), df, out + t);
        continue;
      }
    }
    const auto a = hn::GatherIndex(df, b, ilo);
    const auto c = hn::GatherIndex(df, b, ihi);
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
