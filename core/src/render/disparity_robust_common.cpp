// docs/robust-estimator.md sections 1-8, the parts both implementations share.
#include "render/disparity_robust_common.hpp"

#include <tbb/parallel_for.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <limits>

namespace lf::detail {
namespace {

constexpr double kP1 = 0.02, kP2 = 0.1;  // section 7
constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr int kBoundMargin = 2;           // section 6
constexpr double kCoarseAmbiguity = 0.5;  // section 6: a coarse winner's cost at most half the next

// Sections 7-8 over lo..hi.
DisparityMap aggregate(int rows, int cols, int lo, int hi, const std::vector<double>& data,
                       const std::vector<double>& omega) {
  const int n = hi - lo + 1;
  const size_t mis = size_t(rows) * cols;
  std::vector<double> S(mis * n, 0.0), L(mis * n);
  const int dirs[8][2] = {{0, 1}, {0, -1}, {1, 0}, {-1, 0}, {1, 1}, {-1, -1}, {1, -1}, {-1, 1}};
  for (const auto& r : dirs) {
    const int di = r[0], dj = r[1];
    // Visit p after q = p - r: rows and columns in the direction of r.
    for (int a = 0; a < rows; ++a) {
      const int i = di >= 0 ? a : rows - 1 - a;
      for (int b = 0; b < cols; ++b) {
        const int j = dj >= 0 ? b : cols - 1 - b;
        const size_t p = size_t(i) * cols + j;
        const double* c = &data[p * n];
        double* l = &L[p * n];
        const int qi = i - di, qj = j - dj;
        if (qi < 0 || qi >= rows || qj < 0 || qj >= cols) {
          for (int d = 0; d < n; ++d) l[d] = c[d];
        } else {
          const double* lq = &L[(size_t(qi) * cols + qj) * n];
          const double minq = *std::min_element(lq, lq + n);
          for (int d = 0; d < n; ++d) {
            double m = std::min(lq[d], minq + kP2);
            if (d > 0) m = std::min(m, lq[d - 1] + kP1);
            if (d < n - 1) m = std::min(m, lq[d + 1] + kP1);
            l[d] = c[d] + m - minq;
          }
        }
      }
    }
    for (size_t k = 0; k < S.size(); ++k) S[k] += L[k];
  }
  DisparityMap out(rows, cols);
  out.subpixel.assign(mis, 0.0);
  out.confidence.assign(mis, 0.0);
  out.search_lo = lo, out.search_hi = hi;
  for (size_t p = 0; p < mis; ++p) {
    const double* s = &S[p * n];
    int K = 0;  // an index: the disparity is lo + K
    for (int d = 1; d < n; ++d)
      if (s[d] < s[K]) K = d;  // strict: ties keep the smaller d
    out.k[p] = lo + K;
    double s2 = kInf;
    for (int d = 0; d < n; ++d)
      if (std::abs(d - K) >= 2) s2 = std::min(s2, s[d]);
    out.confidence[p] =
        s2 != kInf && s2 > 0 ? omega[p] * std::clamp(1.0 - s[K] / s2, 0.0, 1.0) : 0.0;
  }
  // Sub-pixel K, once every K is known: none at a depth edge.
  for (int i = 0; i < rows; ++i)
    for (int j = 0; j < cols; ++j) {
      const size_t p = size_t(i) * cols + j;
      const int K = out.k[p] - lo;
      const double* s = &S[p * n];
      bool edge = false;
      for (int a = std::max(0, i - 1); a <= std::min(rows - 1, i + 1); ++a)
        for (int b = std::max(0, j - 1); b <= std::min(cols - 1, j + 1); ++b)
          edge |= std::abs(out.k[size_t(a) * cols + b] - out.k[p]) >= 2;
      double ks = K;
      if (!edge && K > 0 && K < n - 1) {
        const double a = s[K - 1], b = s[K], c = s[K + 1], den = a - 2 * b + c;
        if (den > 0) ks = K + std::clamp((a - c) / (2 * den), -0.5, 0.5);
      }
      out.subpixel[p] = lo + ks;
    }
  return out;
}

void throw_if_cancelled(const EstimateHooks& hooks) {
  if (hooks.cancel && hooks.cancel->load(std::memory_order_relaxed)) throw EstimationCancelled();
}

}  // namespace

std::array<NeighbourSearch, 4> neighbour_searches(const LensletGrid& grid,
                                                  const DisparityGeometry& geo, bool flip) {
  // Without flip a point at column c of MI j is at c - P in MI j + 1 and at
  // c + P in MI j - 1 (synthetic.md's forward model); rows alike.
  const int flipped = flip ? -1 : 1;
  std::array<NeighbourSearch, 4> s{};
  const int di[4] = {0, 0, -1, 1}, dj[4] = {1, -1, 0, 0}, step[4] = {-1, 1, 1, -1};
  for (int n = 0; n < 4; ++n) {
    NeighbourSearch& x = s[n];
    x.di = di[n], x.dj = dj[n];
    x.horizontal = di[n] == 0;
    x.step = step[n] * flipped;
    x.ref = x.horizontal ? geo.col : geo.row;
    const int extent = x.horizontal ? grid.mi_width() : grid.mi_height();
    // geo.max_dh / max_dv: the two-sided limit, already capped by --max-disparity.
    const int cap = x.horizontal ? geo.max_dh : geo.max_dv;
    x.limit = std::min(x.step < 0 ? x.ref : extent - geo.block - x.ref, cap);
  }
  return s;
}

int robust_max_disparity(const std::array<NeighbourSearch, 4>& searches) {
  int D = 0;
  for (const NeighbourSearch& s : searches) D = std::max(D, s.limit);
  return D;
}

std::vector<int64_t> flat_gains(const std::vector<int64_t>& F, int w, int h,
                                const DisparityGeometry& geo, bool whole_block) {
  auto in_region = [&](int r, int c) { return whole_block || in_cross(geo, r, c); };
  auto ring = [&](int r, int c) {
    const int64_t a = 2 * int64_t(r) - (h - 1), b = 2 * int64_t(c) - (w - 1);
    return size_t(std::floor(std::sqrt(double(a * a + b * b)) / 2 + 0.5));
  };
  std::vector<int64_t> sum, count;
  for (int r = 0; r < h; ++r)
    for (int c = 0; c < w; ++c) {
      if (!in_region(r, c)) continue;
      const size_t k = ring(r, c);
      if (k >= sum.size()) sum.resize(k + 1, 0), count.resize(k + 1, 0);
      sum[k] += F[size_t(r) * w + c], ++count[k];
    }
  const size_t k0 = ring(geo.row + (geo.block - 1) / 2, geo.col + (geo.block - 1) / 2);
  std::vector<int64_t> gain(size_t(w) * h, 0);
  for (int r = 0; r < h; ++r)
    for (int c = 0; c < w; ++c) {
      if (!in_region(r, c)) continue;
      const size_t k = ring(r, c);
      int64_t& g = gain[size_t(r) * w + c];
      if (sum[k] == 0) {
        g = 65536;
        continue;
      }
      const double x = std::floor(65536.0 * double(sum[k0]) * double(count[k]) /
                                      (double(count[k0]) * double(sum[k])) +
                                  0.5);
      g = int64_t(std::clamp(x, 0.0, 262144.0));
    }
  return gain;
}

int support_weight(int64_t delta, int64_t maxv) {
  return int(std::floor(15.0 * std::exp(-double(delta) / (0.1 * double(maxv))) + 0.5));
}

double zncc_cost(double cov, double va, double vc) {
  if (va == 0 || vc == 0) return 0.5;
  const double rho = cov / (std::sqrt(va) * std::sqrt(vc));
  return (1.0 - rho) / 2.0;
}

double texture_weight(__int128 va0, int64_t n, int colour_channels, int64_t maxv) {
  const double s =
      std::sqrt(double(va0) / (double(n) * double(n) * colour_channels)) / double(maxv);
  return std::clamp((s - 0.01) / 0.01, 0.0, 1.0);
}

void data_term(double omega, const NeighbourCurves& curves, int lo, int hi, double* out) {
  for (int d = lo; d <= hi; ++d) {
    double& o = out[d - lo];
    if (omega == 0) {
      o = 0;
      continue;
    }
    double sum = 0;
    int defined = 0;
    for (int n = 0; n < curves.count; ++n) {
      const double c = curves.curve[n][d - lo];
      if (c != kInf) sum += c, ++defined;
    }
    o = omega * (defined ? sum / defined : 1.0);
  }
}

DisparityMap estimate_robust(int rows, int cols, int D, DisparitySearch search,
                             const RobustRowTerms& data, const EstimateHooks& hooks) {
  auto cancelled = [&] { return hooks.cancel && hooks.cancel->load(std::memory_order_relaxed); };
  // Section 6: the coarse MIs' data terms over 0..D, kept for the fine pass.
  const bool bounded = search == DisparitySearch::Auto;
  const int full = D + 1;
  std::vector<double> coarse(bounded ? size_t(rows) * cols * full : 0),
      coarse_omega(bounded ? size_t(rows) * cols : 0);
  if (bounded)
    tbb::parallel_for(0, (rows + kCoarseStride - 1) / kCoarseStride, [&](int ci) {
      if (cancelled()) return;
      const int i = ci * kCoarseStride;
      data(
          i, 0, D, [](int j) { return j % kCoarseStride == 0; }, &coarse[size_t(i) * cols * full],
          &coarse_omega[size_t(i) * cols]);
    });
  throw_if_cancelled(hooks);
  int lo = 0, hi = D;
  if (bounded) {
    int found_lo = D + 1, found_hi = -1;
    for (int i = 0; i < rows; i += kCoarseStride)
      for (int j = 0; j < cols; j += kCoarseStride) {
        const size_t p = size_t(i) * cols + j;
        if (coarse_omega[p] != 1.0) continue;
        const double* c = &coarse[p * full];
        const int best = int(std::min_element(c, c + full) - c);  // the first of equal minima
        // Only an unambiguous winner: no other disparity (2 or more away)
        // within a factor 2 of its cost (a periodic texture has several).
        double second = kInf;
        for (int d = 0; d < full; ++d)
          if (std::abs(d - best) >= 2) second = std::min(second, c[d]);
        if (second != kInf && c[best] > second * kCoarseAmbiguity) continue;
        found_lo = std::min(found_lo, best), found_hi = std::max(found_hi, best);
      }
    if (found_hi >= 0)
      lo = std::max(0, found_lo - kBoundMargin), hi = std::min(D, found_hi + kBoundMargin);
  }
  // The data term of every MI on lo..hi; a coarse MI's is the part of its own.
  const int n = hi - lo + 1;
  std::vector<double> terms(size_t(rows) * cols * n), omega(size_t(rows) * cols);
  std::atomic<int> done{0};
  tbb::parallel_for(tbb::blocked_range<int>(0, rows, 1), [&](const tbb::blocked_range<int>& r) {
    for (int i = r.begin(); i != r.end(); ++i) {
      if (cancelled()) return;
      const bool coarse_row = bounded && i % kCoarseStride == 0;
      data(
          i, lo, hi, [&](int j) { return !(coarse_row && j % kCoarseStride == 0); },
          &terms[size_t(i) * cols * n], &omega[size_t(i) * cols]);
      if (coarse_row)
        for (int j = 0; j < cols; j += kCoarseStride) {
          const size_t p = size_t(i) * cols + j;
          std::copy_n(&coarse[p * full + lo], n, &terms[p * n]);
          omega[p] = coarse_omega[p];
        }
      if (hooks.progress) hooks.progress(double(++done) / rows);
    }
  });
  throw_if_cancelled(hooks);
  DisparityMap out = aggregate(rows, cols, lo, hi, terms, omega);
  out.textureless = int(std::count(omega.begin(), omega.end(), 0.0));
  return out;
}

}  // namespace lf::detail
