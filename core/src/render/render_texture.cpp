// Fast AV, SSP and SSPB. Same functions as src/render/reference/, computed
// row by row straight into the caller's storage (render_target.hpp), in
// parallel rows. The kernels are plain loops compiled once per SIMD target
// (Highway's foreach_target: SSE2, SSE4, AVX2, AVX-512) and chosen at run time
// by HWY_DYNAMIC_DISPATCH, so one binary vectorises as wide as the CPU allows.
// The order is required: the targets, then foreach_target (which re-includes
// this file once per target), then highway.
// clang-format off
#undef HWY_TARGET_INCLUDE
#define HWY_TARGET_INCLUDE "render/render_texture.cpp"
#include "render/simd_targets.hpp"
#include <hwy/foreach_target.h>
#include <hwy/highway.h>
// clang-format on

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <stdexcept>
#include <type_traits>
#include <vector>

#include "lfview/render/render.hpp"
#include "render/general_grid.hpp"
#include "render/parallel_rows.hpp"
#include "render/row_store.hpp"
#include "render/sample_access.hpp"
#include "render/sspb_taps.hpp"

HWY_BEFORE_NAMESPACE();
namespace lf {
namespace HWY_NAMESPACE {
namespace {

using detail::kUnit;
using detail::parallel_rows;
using detail::RowStore;
using detail::with_channels;
using detail::with_samples;

void AvKernel(const LightField& lf, const AvParams& p, const RenderTarget& target) {
  const LensletGrid& g = lf.grid;
  const int C = lf.image.channels(), stride = lf.image.width() * C;
  const int r = g.center_row() + p.view.pov_row, c = g.center_col() + p.view.pov_col;
  const RowStore store(target);
  std::vector<size_t> col_offset(g.cols());
  for (int j = 0; j < g.cols(); ++j) col_offset[j] = size_t(g.mi_left(j) + c) * C;
  with_samples(lf.image, [&](const auto* samples) {
    using T = std::remove_cv_t<std::remove_pointer_t<decltype(samples)>>;
    parallel_rows(
        g.rows(),
        [&](int i) {
          thread_local std::vector<float> scratch;
          const auto* row = samples + size_t(g.mi_top(i) + r) * stride;
          float* dst = store.row(i, scratch);
          for (int j = 0; j < g.cols(); ++j)
            for (int ch = 0; ch < C; ++ch) dst[j * C + ch] = row[col_offset[j] + ch] * kUnit<T>;
          store.store(i, dst);
        },
        size_t(g.cols()) * C);
  });
}

void SspKernel(const LightField& lf, const SspParams& p, const RenderTarget& target) {
  const LensletGrid& g = lf.grid;
  const int P = p.patch, stride = lf.image.width() * lf.image.channels();
  const BlockOrigin o = block_origin(g, p.view, P);
  const RowStore store(target);
  std::vector<size_t> col_offset(g.cols());
  for (int j = 0; j < g.cols(); ++j)
    col_offset[j] = size_t(g.mi_left(j) + o.col) * lf.image.channels();
  with_samples(lf.image, [&](const auto* samples) {
    using T = std::remove_cv_t<std::remove_pointer_t<decltype(samples)>>;
    with_channels(lf.image.channels(), [&](auto channels) {
      constexpr int C = decltype(channels)::value;
      // Iterate over source rows in ascending order (the flip mirrors the
      // destination row instead), which keeps the hardware prefetcher on track.
      parallel_rows(target.height, [&](int y_src) {
        const int i = y_src / P, u = y_src % P;
        const int y = p.view.flip ? i * P + P - 1 - u : y_src;
        const T* row = samples + size_t(g.mi_top(i) + o.row + u) * stride;
        if (T* __restrict native = store.template native_row<T>(y)) {  // samples copied as they are
          for (int j = 0; j < g.cols(); ++j, native += P * C) {
            const T* __restrict src = row + col_offset[j];
            if (!p.view.flip) {
              std::memcpy(native, src, sizeof(T) * P * C);
            } else {
              for (int v = 0; v < P; ++v)
                for (int ch = 0; ch < C; ++ch) native[v * C + ch] = src[(P - 1 - v) * C + ch];
            }
          }
          return;
        }
        if (uint8_t* __restrict rgba = store.template rgba_row<T>(y)) {  // the viewer's texture
          for (int j = 0; j < g.cols(); ++j, rgba += P * 4) {
            const T* __restrict src = row + col_offset[j];
            for (int v = 0; v < P; ++v) {
              const T* px = src + (p.view.flip ? P - 1 - v : v) * C;
              for (int c = 0; c < 3; ++c) rgba[v * 4 + c] = uint8_t(px[C >= 3 ? c : 0]);
              rgba[v * 4 + 3] = 255;
            }
          }
          return;
        }
        thread_local std::vector<float> scratch;
        float* const out_row = store.row(y, scratch);
        float* __restrict dst = out_row;  // 8-bit samples could alias floats otherwise
        for (int j = 0; j < g.cols(); ++j, dst += P * C) {
          const T* __restrict src = row + col_offset[j];
          if (!p.view.flip) {
            for (int k = 0; k < P * C; ++k) dst[k] = src[k] * kUnit<T>;  // vectorises
          } else {
            for (int v = 0; v < P; ++v)
              for (int ch = 0; ch < C; ++ch) dst[v * C + ch] = src[(P - 1 - v) * C + ch] * kUnit<T>;
          }
        }
        store.store(y, out_row);
      });
    });
  });
}

namespace hn = hwy::HWY_NAMESPACE;

// d[t] += (wy * w[t]) * s[t] for t in [at, at + Lanes(df)), one vector.
template <class D, class T>
HWY_INLINE void madd_vector(D df, const T* HWY_RESTRICT s, const float* HWY_RESTRICT w, float wy,
                            float* HWY_RESTRICT d, size_t at) {
  const hn::Rebind<T, D> dt;
  const hn::Rebind<int32_t, D> di;
  const auto sv = hn::ConvertTo(df, hn::PromoteTo(di, hn::LoadU(dt, s + at)));
  const auto prod = hn::Mul(hn::Mul(hn::Set(df, wy), hn::LoadU(df, w + at)), sv);
  hn::StoreU(hn::Add(hn::LoadU(df, d + at), prod), df, d + at);
}

// d[t] += (wy * w[t]) * s[t] for t in [0, n): full vectors, then vectors of
// four, then single samples (SSPB's runs are short: most of a run would be
// the scalar tail of the plain loop). The same operations in the same order
// in every part, so a sample's value does not depend on where it falls.
template <class T>
inline void madd_run(const T* HWY_RESTRICT s, const float* HWY_RESTRICT w, float wy,
                     float* HWY_RESTRICT d, size_t n) {
  const hn::ScalableTag<float> df;
  const hn::CappedTag<float, 4> d4;
  size_t t = 0;
  for (const size_t N = hn::Lanes(df); t + N <= n; t += N) madd_vector(df, s, w, wy, d, t);
  for (const size_t N = hn::Lanes(d4); t + N <= n; t += N) madd_vector(d4, s, w, wy, d, t);
  for (; t < n; ++t) d[t] += wy * w[t] * float(s[t]);
}

// One row of SSPB: for each window row reaching it (vertical taps), every
// window's row added whole: a contiguous run of source samples times a
// contiguous run of weights (SspbAxis::window_weights) into a contiguous run
// of the output. Each output pixel gets its windows in the order of the
// window index, as when cell by cell through the horizontal taps.
template <class T, int C>
void sspb_row(const T* samples, size_t stride, const detail::SspbAxis& ty,
              const detail::SspbAxis& tx, int y, bool flip, float* __restrict dst) {
  const int P = tx.P, W = tx.W, width = tx.cells * P;
  std::fill(dst, dst + size_t(width) * C, 0.f);
  thread_local std::vector<T> mirror_buffer;
  mirror_buffer.resize(size_t(W) * C);
  T* __restrict mirrored = mirror_buffer.data();
  const int i = y / P, vy = y % P;
  const float* wys = ty.weights(i);
  for (int dy = 0; dy < ty.taps; ++dy) {
    const detail::SspbAxis::Span& sy = ty.span[dy];
    if (!ty.valid(i, dy) || vy < sy.v0 || vy >= sy.v1) continue;
    const float wy = wys[size_t(dy) * P + vy] * kUnit<T>;
    if (wy == 0.f) continue;  // a weight too small to matter
    const T* row =
        samples + size_t(ty.source(i - ty.reach + dy, sy.u0 + vy - sy.v0, flip)) * stride;
    for (int k = 0; k < tx.cells; ++k) {
      const int x0 = tx.out_start(k), u0 = std::max(0, -x0), u1 = std::min(W, width - x0);
      if (u0 >= u1) continue;
      const float* __restrict w = tx.window_weights(k) + size_t(u0) * C;
      float* __restrict d = dst + size_t(x0 + u0) * C;
      const size_t len = size_t(u1 - u0) * C;
      if (!flip) {  // contiguous
        madd_run(row + size_t(tx.source(k, u0, false)) * C, w, wy, d, len);
      } else {  // the window mirrored: its pixels reversed into `mirrored` first
        const T* __restrict s = row + size_t(tx.source(k, u0, true)) * C;
        for (int v = 0; v < u1 - u0; ++v)
          for (int ch = 0; ch < C; ++ch) mirrored[v * C + ch] = s[ch - ptrdiff_t(v) * C];
        madd_run(mirrored, w, wy, d, len);
      }
    }
  }
}

void SspbKernel(const LightField& lf, const SspbParams& p, const RenderTarget& target) {
  const LensletGrid& g = lf.grid;
  const int P = p.patch, W = p.window, Cn = lf.image.channels();
  const size_t stride = size_t(lf.image.width()) * Cn;
  const BlockOrigin o = block_origin(g, p.view, W);
  const detail::SspbAxis ty(g.rows(), P, W, o.row, p.sigma_y, [&](int i) { return g.mi_top(i); });
  const detail::SspbAxis tx(
      g.cols(), P, W, o.col, p.sigma_x, [&](int j) { return g.mi_left(j); }, Cn);
  const RowStore store(target);
  with_samples(lf.image, [&](const auto* samples) {
    using T = std::remove_cv_t<std::remove_pointer_t<decltype(samples)>>;
    with_channels(Cn, [&](auto channels) {
      constexpr int C = decltype(channels)::value;
      parallel_rows(target.height, [&](int y) {
        thread_local std::vector<float> scratch;
        float* dst = store.row(y, scratch);
        sspb_row<T, C>(samples, stride, ty, tx, y, p.view.flip, dst);
        store.store(y, dst);
      });
    });
  });
}

}  // namespace
}  // namespace HWY_NAMESPACE
}  // namespace lf
HWY_AFTER_NAMESPACE();

#if HWY_ONCE
namespace lf {
namespace {

HWY_EXPORT(AvKernel);
HWY_EXPORT(SspKernel);
HWY_EXPORT(SspbKernel);

using detail::require_target;

}  // namespace

void render_av(const LightField& lf, const AvParams& p, const RenderTarget& target) {
  if (!lf.grid.rectilinear())  // hexagonal or rotated (docs/hexagonal-and-rotated-grids.md)
    return general::render_av(lf, p, target);
  validate(lf.grid, p);
  require_target(target, lf.grid.cols(), lf.grid.rows(), lf.image.channels(), "AV");
  HWY_DYNAMIC_DISPATCH(AvKernel)(lf, p, target);
}

void render_ssp(const LightField& lf, const SspParams& p, const RenderTarget& target) {
  if (!lf.grid.rectilinear())  // hexagonal or rotated (docs/hexagonal-and-rotated-grids.md)
    return general::render_ssp(lf, p, target);
  validate(lf.grid, p);
  require_target(target, lf.grid.cols() * p.patch, lf.grid.rows() * p.patch, lf.image.channels(),
                 "SSP");
  HWY_DYNAMIC_DISPATCH(SspKernel)(lf, p, target);
}

void render_sspb(const LightField& lf, const SspbParams& params, const RenderTarget& target) {
  if (!lf.grid.rectilinear())  // hexagonal or rotated (docs/hexagonal-and-rotated-grids.md)
    return general::render_sspb(lf, params, target);
  const SspbParams p = resolve(lf.grid, params);
  require_target(target, lf.grid.cols() * p.patch, lf.grid.rows() * p.patch, lf.image.channels(),
                 "SSPB");
  HWY_DYNAMIC_DISPATCH(SspbKernel)(lf, p, target);
}

ImageF render_av(const LightField& lf, const AvParams& p) {
  if (!lf.grid.rectilinear())  // hexagonal or rotated (docs/hexagonal-and-rotated-grids.md)
    return general::render_av(lf, p, false);
  ImageF out = ImageF::uninitialized(lf.grid.cols(), lf.grid.rows(), lf.image.channels());
  render_av(lf, p, target_of(out));
  return out;
}

ImageF render_ssp(const LightField& lf, const SspParams& p) {
  if (!lf.grid.rectilinear())  // hexagonal or rotated (docs/hexagonal-and-rotated-grids.md)
    return general::render_ssp(lf, p, false);
  validate(lf.grid, p);
  ImageF out = ImageF::uninitialized(lf.grid.cols() * p.patch, lf.grid.rows() * p.patch,
                                     lf.image.channels());
  render_ssp(lf, p, target_of(out));
  return out;
}

ImageF render_sspb(const LightField& lf, const SspbParams& params) {
  if (!lf.grid.rectilinear())  // hexagonal or rotated (docs/hexagonal-and-rotated-grids.md)
    return general::render_sspb(lf, params, false);
  const SspbParams p = resolve(lf.grid, params);
  ImageF out = ImageF::uninitialized(lf.grid.cols() * p.patch, lf.grid.rows() * p.patch,
                                     lf.image.channels());
  render_sspb(lf, p, target_of(out));
  return out;
}

}  // namespace lf
#endif  // HWY_ONCE
