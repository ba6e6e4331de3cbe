// Fast hexagonal disparity estimation (docs/hexagonal-and-rotated-grids.md
// section 6): the reference's candidates and exact comparison, each SSD
// stopped as soon as it can no longer win, micro images in parallel
// (wavefronts of constant 2i + j when alpha > 0, so that raster order holds).
#include <tbb/parallel_for.h>

#include <algorithm>
#include <atomic>
#include <cstdlib>
#include <limits>
#include <type_traits>
#include <vector>

#include "lfview/util/error.hpp"
#include "render/disparity_cost.hpp"
#include "render/hex/hex_render.hpp"
#include "render/sample_access.hpp"

namespace lf::hex {
namespace {

// The SSD of the reference block (scaled to 1/256 steps) against the
// candidate read bilinearly in sixteenths; stops once above `limit`.
template <class T>
int64_t block_ssd(const T* a, const T* b, size_t stride, int B, int C, int Cc, int qy, int qx,
                  int64_t limit) {
  const int w00 = (16 - qx) * (16 - qy), w01 = qx * (16 - qy), w10 = (16 - qx) * qy, w11 = qx * qy;
  int64_t sum = 0;
  for (int u = 0; u < B; ++u, a += stride, b += stride) {
    const T* b1 = qy ? b + stride : b;
    for (int v = 0; v < B; ++v)
      for (int ch = 0; ch < Cc; ++ch) {
        const int k = v * C + ch, k1 = qx ? k + C : k;
        const int64_t interpolated = int64_t(w00) * b[k] + int64_t(w01) * b[k1] +
                                     int64_t(w10) * b1[k] + int64_t(w11) * b1[k1];
        const int64_t d = int64_t(a[k]) * kBilinearScale - interpolated;
        sum += d * d;
      }
    if (sum > limit) return sum;  // already worse than the best: stop
  }
  return sum;
}

}  // namespace

DisparityMap estimate_disparity(const LightField& s, const Stagger& st, const DisparityParams& p,
                                const EstimateHooks& hooks) {
  const LensletGrid& g = s.grid;
  if (g.rows() * g.cols() < 2)
    throw InputError("the grid has a single micro image: no neighbour to estimate disparity from");
  const DisparityGeometry geo = disparity_geometry(s, p);
  const int B = geo.block, h = g.mi_height(), w = g.mi_width(), C = s.image.channels();
  const int64_t maxv = s.image.bits() == 16 ? 65535 : 255;
  if (__int128(B) * B * geo.colour_channels * (maxv * kBilinearScale) * (maxv * kBilinearScale) >
      __int128(INT64_MAX))
    throw InputError("--block " + std::to_string(B) +
                     ": too large for the exact costs of a hexagonal grid at 16 bits (at most "
                     "103 for colour images)");
  const int64_t D =
      int64_t(B) * B * geo.colour_channels * (maxv * kBilinearScale) * (maxv * kBilinearScale);
  const int limit = p.max_disparity < 0 ? std::numeric_limits<int>::max() : p.max_disparity;
  const size_t stride = size_t(s.image.width()) * C;
  const int reach = std::max(w, h) * 2 + 2;
  DisparityMap K(g.rows(), g.cols());
  std::atomic<long> done{0};
  const long total = long(g.rows()) * g.cols();
  detail::with_samples(s.image, [&](const auto* samples) {
    using T = std::remove_cv_t<std::remove_pointer_t<decltype(samples)>>;
    auto estimate = [&](int i, int j) {
      Neighbour nb[6];
      const int count = hex_neighbours(g, st, i, j, nb);
      int earlier[3], e = 0;
      for (int n = 0; n < count; ++n)
        if (nb[n].i < i || (nb[n].i == i && nb[n].j < j)) earlier[e++] = K.at(nb[n].i, nb[n].j);
      const detail::CostContext ctx =
          detail::make_cost_context_mean(D, p.alpha, geo.maxd, earlier, e);
      const T* a = samples + size_t(i * h + geo.row) * stride + size_t(j * w + geo.col) * C;
      int sum = 0;
      for (int n = 0; n < count; ++n) {
        bool have = false;
        detail::Candidate best;
        const T* base = samples + size_t(nb[n].i * h) * stride + size_t(nb[n].j * w) * C;
        for (int t = -reach; t <= reach; ++t) {
          const CandidatePosition cp = candidate_position(nb[n], t);
          const int r0 = geo.row + cp.dr, c0 = geo.col + cp.dc;
          if (r0 < 0 || c0 < 0 || r0 + B + (cp.qy > 0) > h || c0 + B + (cp.qx > 0) > w ||
              std::abs(t) > limit)
            continue;
          const int d = std::abs(t);
          const int64_t cap =
              have ? detail::ssd_limit(ctx, best, d) : std::numeric_limits<int64_t>::max();
          if (cap < 0) continue;  // even a perfect match loses
          const int64_t ssd = block_ssd(a, base + size_t(r0) * stride + size_t(c0) * C, stride, B,
                                        C, geo.colour_channels, cp.qy, cp.qx, cap);
          if (have && ssd > cap) continue;
          const detail::Candidate c{ssd, d};
          if (!have || detail::better(ctx, c, best)) best = c;
          have = true;
        }
        sum += best.d;
      }
      K.at(i, j) = (2 * sum + count) / (2 * count);
      const long now = ++done;
      if (hooks.progress && now % 64 == 0) hooks.progress(double(now) / total);
    };
    auto cancelled = [&] { return hooks.cancel && hooks.cancel->load(); };
    if (p.alpha == 0) {
      tbb::parallel_for(0, g.rows(), [&](int i) {
        if (cancelled()) return;
        for (int j = 0; j < g.cols(); ++j) estimate(i, j);
      });
    } else {
      // (i, j) needs (i, j-1), (i-1, j-1+s) and (i-1, j+s): all on wavefront 2i + j - 1 or less.
      for (int front = 0; front <= 2 * (g.rows() - 1) + g.cols() - 1; ++front) {
        if (cancelled()) break;
        const int lo = std::max(0, (front - (g.cols() - 1) + 1) / 2),
                  hi = std::min(g.rows() - 1, front / 2);
        tbb::parallel_for(lo, hi + 1, [&](int i) { estimate(i, front - 2 * i); });
      }
    }
  });
  if (hooks.cancel && hooks.cancel->load()) throw EstimationCancelled();
  if (hooks.progress) hooks.progress(1.0);
  return K;
}

}  // namespace lf::hex
