// Fast AV, SSP and SSPB. Same functions as src/reference/, computed with
// precomputed offsets, separable blending weights and parallel rows.
#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <type_traits>
#include <vector>

#include "lfview/render/render.hpp"
#include "render/relative_gauss.hpp"
#include "render/sample_access.hpp"

namespace lf {
namespace {

using detail::kUnit;
using detail::with_channels;
using detail::with_samples;

// Rows in parallel; small outputs (AV's one pixel per MI) stay on this thread,
// where starting workers would cost more than the work.
template <class Body>
void parallel_rows(int rows, Body&& body, size_t samples_per_row = 1 << 16) {
  if (size_t(rows) * samples_per_row < (size_t(1) << 12)) {
    for (int y = 0; y < rows; ++y) body(y);
    return;
  }
  tbb::parallel_for(tbb::blocked_range<int>(0, rows, 4), [&](const tbb::blocked_range<int>& r) {
    for (int y = r.begin(); y != r.end(); ++y) body(y);
  });
}

}  // namespace

ImageF render_av(const LightField& lf, const AvParams& p) {
  validate(lf.grid, p);
  const LensletGrid& g = lf.grid;
  const int C = lf.image.channels(), stride = lf.image.width() * C;
  const int r = g.center_row() + p.view.pov_row, c = g.center_col() + p.view.pov_col;
  ImageF out(g.cols(), g.rows(), C);
  std::vector<size_t> col_offset(g.cols());
  for (int j = 0; j < g.cols(); ++j) col_offset[j] = size_t(g.mi_left(j) + c) * C;
  with_samples(lf.image, [&](const auto* samples) {
    using T = std::remove_cv_t<std::remove_pointer_t<decltype(samples)>>;
    parallel_rows(
        g.rows(),
        [&](int i) {
          const auto* row = samples + size_t(g.mi_top(i) + r) * stride;
          float* dst = &out.at(0, i, 0);
          for (int j = 0; j < g.cols(); ++j)
            for (int ch = 0; ch < C; ++ch) dst[j * C + ch] = row[col_offset[j] + ch] * kUnit<T>;
        },
        size_t(g.cols()) * C);
  });
  return out;
}

ImageF render_ssp(const LightField& lf, const SspParams& p) {
  validate(lf.grid, p);
  const LensletGrid& g = lf.grid;
  const int P = p.patch, stride = lf.image.width() * lf.image.channels();
  const BlockOrigin o = block_origin(g, p.view, P);
  ImageF out(g.cols() * P, g.rows() * P, lf.image.channels());
  with_samples(lf.image, [&](const auto* samples) {
    using T = std::remove_cv_t<std::remove_pointer_t<decltype(samples)>>;
    with_channels(lf.image.channels(), [&](auto channels) {
      constexpr int C = decltype(channels)::value;
      // Iterate over source rows in ascending order (the flip mirrors the
      // destination row instead), which keeps the hardware prefetcher on track.
      parallel_rows(out.height, [&](int y_src) {
        const int i = y_src / P, u = y_src % P;
        const int y = p.view.flip ? i * P + P - 1 - u : y_src;
        const T* row = samples + size_t(g.mi_top(i) + o.row + u) * stride;
        float* __restrict dst = &out.at(0, y, 0);  // 8-bit samples could alias floats otherwise
        for (int j = 0; j < g.cols(); ++j, dst += P * C) {
          const T* __restrict src = row + size_t(g.mi_left(j) + o.col) * C;
          for (int k = 0; k < P * C; ++k) dst[k] = src[k] * kUnit<T>;  // vectorises
          if (p.view.flip)  // then mirror the patch row in place (cheap: it is in L1)
            for (int a = 0, b = P - 1; a < b; ++a, --b)
              for (int ch = 0; ch < C; ++ch) std::swap(dst[a * C + ch], dst[b * C + ch]);
        }
      });
    });
  });
  return out;
}

namespace {

// The windows that reach each output coordinate along one axis. SSPB's weight
// is separable (eq. 10) and the set of windows reaching an output pixel is a
// product (rows of windows x columns of windows), so the normalised weight of
// each contribution is the product of two normalised 1-D weights.
struct AxisTaps {
  int taps = 0;               // slots per output coordinate
  std::vector<int> src;       // source pixel coordinate in the lenslet image
  std::vector<float> weight;  // normalised; 0 for unused slots
};

template <class MiStart>
AxisTaps axis_taps(int cells, int P, int W, int origin, bool flip, double sigma, MiStart mi_start) {
  const int m = (W - 1) / 2;
  const int reach = m / P + 1;  // windows this many cells away can still reach
  AxisTaps t;
  t.taps = 2 * reach + 1;
  const int n = cells * P;
  t.src.assign(size_t(n) * t.taps, 0);
  t.weight.assign(size_t(n) * t.taps, 0.f);
  std::vector<long> q(t.taps);
  std::vector<double> lw(t.taps);
  for (int x = 0; x < n; ++x) {
    const int cell = x / P;
    int used = 0;
    long q_min = std::numeric_limits<long>::max();
    int first_src = 0;
    for (int k = cell - reach; k <= cell + reach; ++k) {
      const int u = x - (k * P + (P - 1) / 2 - m);
      if (k < 0 || k >= cells || u < 0 || u >= W) continue;
      q[used] = long(u - m) * (u - m);
      q_min = std::min(q_min, q[used]);
      t.src[size_t(x) * t.taps + used] = mi_start(k) + origin + (flip ? W - 1 - u : u);
      if (used == 0) first_src = t.src[size_t(x) * t.taps];
      ++used;
    }
    // Weights relative to the largest one (the nearest window centre), with
    // the squared offsets compared as integers: sigma -> 0 tends to SSP and no
    // sigma gives 0/0 (spec section 4).
    for (int s = 0; s < used; ++s) lw[s] = detail::relative_log_gauss(q[s] - q_min, sigma);
    double total = 0;
    for (int s = 0; s < used; ++s) total += (lw[s] = std::exp(lw[s]));
    for (int s = 0; s < t.taps; ++s) {
      size_t k = size_t(x) * t.taps + s;
      if (s < used) {
        t.weight[k] = float(lw[s] / total);
      } else {
        t.src[k] = first_src;  // a valid address with weight 0
      }
    }
  }
  return t;
}

}  // namespace

ImageF render_sspb(const LightField& lf, const SspbParams& params) {
  const SspbParams p = resolve(lf.grid, params);
  const LensletGrid& g = lf.grid;
  const int P = p.patch, W = p.window, Cn = lf.image.channels(), stride = lf.image.width() * Cn;
  const BlockOrigin o = block_origin(g, p.view, W);
  const AxisTaps ty =
      axis_taps(g.rows(), P, W, o.row, p.view.flip, p.sigma_y, [&](int i) { return g.mi_top(i); });
  AxisTaps tx =
      axis_taps(g.cols(), P, W, o.col, p.view.flip, p.sigma_x, [&](int j) { return g.mi_left(j); });
  for (int& s : tx.src) s *= Cn;  // to sample offsets within a row
  ImageF out(g.cols() * P, g.rows() * P, Cn);
  with_samples(lf.image, [&](const auto* samples) {
    using T = std::remove_cv_t<std::remove_pointer_t<decltype(samples)>>;
    with_channels(Cn, [&](auto channels) {
      constexpr int C = decltype(channels)::value;
      parallel_rows(out.height, [&](int y) {
        float* dst = &out.at(0, y, 0);
        for (int a = 0; a < ty.taps; ++a) {
          const float wy = ty.weight[size_t(y) * ty.taps + a] * kUnit<T>;
          if (wy == 0.f) continue;  // an unused slot, or a weight too small to matter
          const T* row = samples + size_t(ty.src[size_t(y) * ty.taps + a]) * stride;
          const int* src = tx.src.data();
          const float* wx = tx.weight.data();
          for (int x = 0; x < out.width; ++x, src += tx.taps, wx += tx.taps) {
            float acc[C] = {};
            for (int b = 0; b < tx.taps; ++b) {
              const T* px = row + src[b];
              for (int ch = 0; ch < C; ++ch) acc[ch] += wx[b] * px[ch];
            }
            for (int ch = 0; ch < C; ++ch) dst[x * C + ch] += wy * acc[ch];
          }
        }
      });
    });
  });
  return out;
}

}  // namespace lf
