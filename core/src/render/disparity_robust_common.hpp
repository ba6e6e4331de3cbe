#pragma once
// The parts of the robust estimator (docs/robust-estimator.md) that the fast
// path and the reference share: the geometry of the one-sided search
// (section 1), the double formulas applied to exact integers (sections 2-5),
// the coarse pass and its bound (section 6), and the aggregation and outputs
// (sections 7-8), which cost O(MIs * D) and are negligible beside the
// matching. Each implementation supplies only its data term.
#include <array>
#include <cstdint>
#include <cstdlib>
#include <functional>
#include <vector>

#include "lfview/render/disparity.hpp"

namespace lf::detail {

// Section 1: one neighbour's candidates. The candidate of disparity d starts
// at ref + step * d along the search axis (columns when horizontal, rows
// otherwise), ref being the reference block's col or row; d <= limit.
struct NeighbourSearch {
  int di = 0, dj = 0;  // the neighbour is MI (i + di, j + dj)
  bool horizontal = true;
  int step = 1;   // +1 or -1
  int limit = 0;  // the largest d inside the MI (and --max-disparity)
  int ref = 0;    // geo.col or geo.row
};
// Right, left, top, bottom, for a flipped (Keplerian) camera or not.
std::array<NeighbourSearch, 4> neighbour_searches(const LensletGrid& grid,
                                                  const DisparityGeometry& geo, bool flip);
// D: the largest d any neighbour allows.
int robust_max_disparity(const std::array<NeighbourSearch, 4>& searches);

// Section 6: the coarse MIs (every 3x3 group of MIs holds one); section 2
// sums the flat field over them.
constexpr int kCoarseStride = 3;
inline bool is_coarse(int i, int j) {
  return i % kCoarseStride == 0 && j % kCoarseStride == 0;
}
// Section 2: whether MI pixel (r, c) is in the cross the estimator reads.
inline bool in_cross(const DisparityGeometry& geo, int r, int c) {
  return (r >= geo.row && r < geo.row + geo.block) || (c >= geo.col && c < geo.col + geo.block);
}
// Section 2: the gain G of every cross pixel (w x h, row-major; 0 outside the
// cross) from the flat-field sums F of the cross pixels (same layout); with
// whole_block, of every pixel of the block (a hexagonal grid's region,
// docs/hexagonal-and-rotated-grids.md 6.1).
std::vector<int64_t> flat_gains(const std::vector<int64_t>& F, int w, int h,
                                const DisparityGeometry& geo, bool whole_block = false);
// The working sample of native sample s under gain g.
inline int64_t working_sample(int64_t s, int64_t g, int64_t maxv) {
  const int64_t v = (s * g + 32768) >> 16;
  return v < maxv ? v : maxv;
}

// Section 3: the weight of a pixel at colour distance delta from the centre.
int support_weight(int64_t delta, int64_t maxv);

// Section 4: m = (1 - rho) / 2 from the exact cov, va, vc (each converted to
// the nearest double: the same double whichever integer type holds them).
double zncc_cost(double cov, double va, double vc);

// Section 5: omega from the reference block's exact unweighted va0.
double texture_weight(__int128 va0, int64_t n, int colour_channels, int64_t maxv);

// The references' samples (section 2 written out): the flat field summed
// pixel by pixel over every MI, over the cross (whole_block: the whole
// block, a hexagonal grid's region), and each pixel's native and working
// sample read from the image. A rectangular grid (or stack) of MIs.
class ReferenceSamples {
 public:
  ReferenceSamples(const LightField& lf, const DisparityGeometry& geo, bool whole_block)
      : im_(lf.image), g_(lf.grid), maxv_(lf.image.bits() == 16 ? 65535 : 255) {
    const int w = g_.mi_width(), h = g_.mi_height();
    std::vector<int64_t> f(size_t(w) * h, 0);
    for (int i = 0; i < g_.rows(); ++i)
      for (int j = 0; j < g_.cols(); ++j)
        for (int r = 0; r < h; ++r)
          for (int c = 0; c < w; ++c)
            for (int ch = 0; ch < geo.colour_channels; ++ch)
              if (whole_block || in_cross(geo, r, c)) f[size_t(r) * w + c] += raw(i, j, r, c, ch);
    gain_ = flat_gains(f, w, h, geo, whole_block);
  }
  int64_t maxv() const { return maxv_; }
  // The native and the working sample of pixel (r, c) of MI (i, j).
  int64_t raw(int i, int j, int r, int c, int ch) const {
    const size_t k =
        (size_t(g_.mi_top(i) + r) * im_.width() + g_.mi_left(j) + c) * im_.channels() + ch;
    return im_.bits() == 16 ? im_.data16()[k] : im_.data8()[k];
  }
  int64_t at(int i, int j, int r, int c, int ch) const {
    return working_sample(raw(i, j, r, c, ch), gain_[size_t(r) * g_.mi_width() + c], maxv_);
  }

 private:
  const Image& im_;
  const LensletGrid& g_;
  int64_t maxv_;
  std::vector<int64_t> gain_;
};

// Sections 3 and 5 on a reference block of B x B pixels, written out as the
// references do: each pixel's support weight into w (row-major, from the
// working samples working(u, v, ch)) and the returned omega (from the native
// samples native(u, v, ch)).
template <class Native, class Working>
double reference_block_weights(int B, int Cc, int64_t maxv, const Native& native,
                               const Working& working, std::vector<int64_t>& w) {
  const int64_t N = int64_t(B) * B;
  __int128 va0 = 0;
  for (int ch = 0; ch < Cc; ++ch) {
    int64_t sum = 0, sq = 0;
    for (int u = 0; u < B; ++u)
      for (int v = 0; v < B; ++v) {
        const int64_t x = native(u, v, ch);
        sum += x, sq += x * x;
      }
    va0 += __int128(N) * sq - __int128(sum) * sum;
  }
  w.assign(static_cast<size_t>(N), 0);
  for (int u = 0; u < B; ++u)
    for (int v = 0; v < B; ++v) {
      int64_t delta = 0;
      for (int ch = 0; ch < Cc; ++ch)
        delta += std::abs(working(u, v, ch) - working(B / 2, B / 2, ch));
      w[size_t(u) * B + v] = support_weight(delta, maxv);
    }
  return texture_weight(va0, N, Cc, maxv);
}

// Section 4 written out: the matching cost m of the candidate block
// candidate(u, v, ch) against the reference block a(u, v, ch) under weights w,
// every sum an exact 128-bit integer.
template <class A, class Candidate>
double reference_matching_cost(int B, int Cc, const std::vector<int64_t>& w, const A& a,
                               const Candidate& candidate) {
  __int128 cov = 0, va = 0, vc = 0;
  for (int ch = 0; ch < Cc; ++ch) {
    __int128 sw = 0, sa = 0, saa = 0, sc = 0, scc = 0, sac = 0;
    for (int u = 0; u < B; ++u)
      for (int v = 0; v < B; ++v) {
        const __int128 k = w[size_t(u) * B + v], x = a(u, v, ch), c = candidate(u, v, ch);
        sw += k, sa += k * x, saa += k * x * x, sc += k * c, scc += k * c * c, sac += k * x * c;
      }
    cov += sw * sac - sa * sc;
    va += sw * saa - sa * sa;
    vc += sw * scc - sc * sc;
  }
  return zncc_cost(double(cov), double(va), double(vc));
}

// Per-neighbour curves of one MI over lo..hi: c_n(d) at [d - lo],
// +infinity where undefined.
struct NeighbourCurves {
  // Neighbours inside the grid, in order right, left, top, bottom (six on a
  // hexagonal grid, in its order: left, right, two above, two below).
  int count = 0;
  std::vector<double> curve[6];  // hi - lo + 1 values each
};

// Section 5: the data term C(p, lo..hi) of one MI into `out`.
void data_term(double omega, const NeighbourCurves& curves, int lo, int hi, double* out);

// One implementation's data terms (section 5) of MI row i over lo..hi: for
// every column j with want(j), C(p, lo..hi) into out + j * (hi - lo + 1) and
// omega into omega[j]. Called for several rows at once from several threads.
using RobustRowTerms = std::function<void(
    int i, int lo, int hi, const std::function<bool(int j)>& want, double* out, double* omega)>;

// Sections 6-8 around the data terms: the coarse pass and its bound (unless
// search is Full), the data term of every MI inside it, SGM and the outputs.
// Deterministic whatever the schedule; polls hooks.cancel between MI rows.
DisparityMap estimate_robust(int rows, int cols, int D, DisparitySearch search,
                             const RobustRowTerms& data, const EstimateHooks& hooks = {});

}  // namespace lf::detail
