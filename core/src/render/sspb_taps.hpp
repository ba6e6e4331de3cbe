#pragma once
// SSPB's blending along one axis (spec section 4), laid out for contiguous
// inner loops. The weight is separable (eq. 10): along an axis, output pixel
// v of cell j gets window k = j - reach + d (tap slot d) at window pixel
// u = u0[d] + v - v0[d] for v in [v0[d], v1[d]), the same run for every
// cell. Normalised weights depend on the cell only near the borders (where
// windows are missing), so cells share one table in the interior: no
// per-pixel index or weight tables, whose traffic exceeded the image's.
#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "render/relative_gauss.hpp"

namespace lf::detail {

class SspbAxis {
 public:
  struct Span {
    int v0 = 0, v1 = 0, u0 = 0;  // cell pixels [v0, v1) read window pixels u0, u0 + 1, ...
  };
  int cells = 0, P = 1, W = 1, m = 0, reach = 0, taps = 0, channels = 1;
  std::vector<Span> span;  // per tap slot

  // `channels` repeats each weight that many times (interleaved samples).
  template <class MiStart>
  SspbAxis(int cells_, int P_, int W_, int origin, double sigma, MiStart mi_start,
           int channels_ = 1)
      : cells(cells_),
        P(P_),
        W(W_),
        m((W_ - 1) / 2),
        reach(m / P_ + 1),
        taps(2 * reach + 1),
        channels(channels_) {
    span.resize(taps);
    for (int d = 0; d < taps; ++d) {
      const int shift = (reach - d) * P - (P - 1) / 2 + m;  // u = shift + v
      Span& s = span[d];
      s.v0 = std::max(0, -shift);
      s.v1 = std::min(P, W - shift);
      s.u0 = shift + s.v0;
    }
    start_.resize(cells);
    for (int k = 0; k < cells; ++k) start_[k] = mi_start(k) + origin;
    // A cell's weights differ only within `reach` cells of a border (windows
    // missing there); a window's only within 2 reach (its cells' do).
    table_of_ = shared_tables(reach, [&](int j) { return add_table(j, sigma); });
    window_of_ = shared_tables(2 * reach, [&](int k) { return add_window_table(k); });
  }

  // taps x (P * channels) weights of a cell, tap slot major.
  const float* weights(int cell) const {
    return table_.data() + size_t(table_of_[cell]) * taps * P * channels;
  }
  // The output pixel (along this axis) that window k's pixel 0 lands on.
  int out_start(int k) const { return k * P + (P - 1) / 2 - m; }
  // The same weights window by window: window k's pixel u (channels
  // interleaved) at [u * channels], the weight its output pixel
  // out_start(k) + u gets from it; 0 where that pixel lies off the raster. A
  // window's row is then one contiguous run of weights, samples and output.
  // Windows whose cells are all interior share one table, as the cells do.
  const float* window_weights(int k) const {
    return window_table_.data() + size_t(window_of_[k]) * W * channels;
  }
  // Sample coordinate (along this axis) of window k's pixel 0.
  int origin(int k) const { return start_[k]; }
  // The window pixel read for window pixel u; the flip mirrors the window.
  int source(int k, int u, bool flip) const { return start_[k] + (flip ? W - 1 - u : u); }
  bool valid(int cell, int d) const {
    const int k = cell - reach + d;
    return k >= 0 && k < cells && span[d].v0 < span[d].v1;
  }

 private:
  // Weights relative to the largest one (the nearest window centre), with
  // the squared offsets compared as integers (relative_gauss.hpp).
  int add_table(int j, double sigma) {
    const size_t base = table_.size();
    table_.resize(base + size_t(taps) * P * channels, 0.f);
    std::vector<long> q(taps);
    std::vector<double> lw(taps);
    for (int v = 0; v < P; ++v) {
      long q_min = std::numeric_limits<long>::max();
      for (int d = 0; d < taps; ++d) {
        q[d] = -1;
        if (!valid(j, d) || v < span[d].v0 || v >= span[d].v1) continue;
        const int u = span[d].u0 + v - span[d].v0;
        q[d] = long(u - m) * (u - m);
        q_min = std::min(q_min, q[d]);
      }
      double total = 0;
      for (int d = 0; d < taps; ++d) {
        if (q[d] < 0) continue;
        lw[d] = std::exp(relative_log_gauss(q[d] - q_min, sigma));
        total += lw[d];
      }
      for (int d = 0; d < taps; ++d)
        if (q[d] >= 0)
          for (int ch = 0; ch < channels; ++ch)
            table_[base + (size_t(d) * P + v) * channels + ch] = float(lw[d] / total);
    }
    return int(base / (size_t(taps) * P * channels));
  }

  // The table of each of the `cells` indices: add(k) makes a new one, except
  // that every index at least `margin` from both ends shares the first such.
  template <class Add>
  std::vector<int> shared_tables(int margin, Add add) const {
    std::vector<int> of(cells, -1);
    int interior = -1;
    for (int k = 0; k < cells; ++k) {
      const bool inner = k >= margin && k < cells - margin;
      of[k] = inner && interior >= 0 ? interior : add(k);
      if (inner) interior = of[k];
    }
    return of;
  }

  int add_window_table(int k) {
    const size_t base = window_table_.size();
    window_table_.resize(base + size_t(W) * channels, 0.f);
    for (int u = 0; u < W; ++u) {
      const int x = out_start(k) + u;
      if (x < 0 || x >= cells * P) continue;
      const int j = x / P, v = x % P, d = k - j + reach;
      for (int ch = 0; ch < channels; ++ch)
        window_table_[base + size_t(u) * channels + ch] =
            weights(j)[(size_t(d) * P + v) * channels + ch];
    }
    return int(base / (size_t(W) * channels));
  }

  std::vector<int> start_, table_of_, window_of_;
  std::vector<float> table_, window_table_;
};

}  // namespace lf::detail
