// The robust estimator on a hexagonal grid, fast (docs/hexagonal-and-
// rotated-grids.md section 6.1): the reference's function
// (hex_disparity_robust.cpp) with the same exact integers, but
//  - the flat field is summed in parallel (integer sums: any order);
//  - each MI's working samples are made once per MI and neighbour, into a
//    scratch block, not per candidate pixel and tap;
//  - the reference block's sums (Sw, SA, SAA) once per MI, the candidate's
//    (SC, SCC, SAC) in 64 bits where they cannot overflow (then cov, va, vc
//    in 128 bits, as the reference), else in 128.
// Equal to the reference bit for bit (tests/render/test_hex_render.cpp).
#include <tbb/combinable.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <cstdlib>
#include <limits>
#include <vector>

#include "render/disparity_robust_common.hpp"
#include "render/hex/hex_render.hpp"
#include "render/sample_access.hpp"

namespace lf::hex {
namespace {

template <class T>
struct Estimator {
  const LightField& s;
  const Stagger& st;
  const DisparityParams& p;
  const DisparityGeometry geo;
  const LensletGrid& g;
  const T* samples;
  const int B, Cc, C, w, h, limit;
  const int64_t maxv;
  const bool flip;
  std::vector<int64_t> gain;

  Estimator(const LightField& stack, const Stagger& stagger, const DisparityParams& params,
            const T* data)
      : s(stack),
        st(stagger),
        p(params),
        geo(disparity_geometry(stack, params)),
        g(stack.grid),
        samples(data),
        B(geo.block),
        Cc(geo.colour_channels),
        C(stack.image.channels()),
        w(g.mi_width()),
        h(g.mi_height()),
        limit(params.max_disparity < 0 ? std::numeric_limits<int>::max() : params.max_disparity),
        maxv(sizeof(T) == 2 ? 65535 : 255),
        flip(stack.flip) {
    // The flat field over the whole block of every MI, summed per MI row in
    // parallel (exact integers), then its gains.
    tbb::combinable<std::vector<int64_t>> parts(
        [&] { return std::vector<int64_t>(size_t(w) * h, 0); });
    tbb::parallel_for(0, g.rows(), [&](int i) {
      std::vector<int64_t>& f = parts.local();
      for (int j = 0; j < g.cols(); ++j)
        for (int r = 0; r < h; ++r) {
          const T* row = pixel(i, j, r, 0);
          for (int c = 0; c < w; ++c)
            for (int ch = 0; ch < Cc; ++ch) f[size_t(r) * w + c] += row[size_t(c) * C + ch];
        }
    });
    std::vector<int64_t> f(size_t(w) * h, 0);
    parts.combine_each([&](const std::vector<int64_t>& part) {
      for (size_t k = 0; k < f.size(); ++k) f[k] += part[k];
    });
    gain = detail::flat_gains(f, w, h, geo, true);
  }

  const T* pixel(int i, int j, int r, int c) const {
    return samples + (size_t(g.mi_top(i) + r) * s.image.width() + g.mi_left(j) + c) * C;
  }
  // MI (i, j)'s working samples, h x w x Cc.
  void working_block(int i, int j, std::vector<int32_t>& out) const {
    out.resize(size_t(w) * h * Cc);
    for (int r = 0; r < h; ++r) {
      const T* row = pixel(i, j, r, 0);
      for (int c = 0; c < w; ++c) {
        const int64_t gn = gain[size_t(r) * w + c];
        for (int ch = 0; ch < Cc; ++ch)
          out[(size_t(r) * w + c) * Cc + ch] =
              int32_t(detail::working_sample(row[size_t(c) * C + ch], gn, maxv));
      }
    }
  }

  // The data term of MI (i, j) over lo..hi into out; returns omega.
  template <class Acc>
  double data(int i, int j, int lo, int hi, double* out, std::vector<int32_t>& own,
              std::vector<int32_t>& other, std::vector<int32_t>& cand) const {
    const int64_t N = int64_t(B) * B;
    working_block(i, j, own);
    auto A = [&](int u, int v, int ch) {
      return int64_t(own[(size_t(geo.row + u) * w + geo.col + v) * Cc + ch]);
    };
    std::vector<int64_t> wt;
    const double omega = detail::reference_block_weights(
        B, Cc, maxv,
        [&](int u, int v, int ch) { return int64_t(pixel(i, j, geo.row + u, geo.col + v)[ch]); }, A,
        wt);
    // The reference block's sums, per channel (the same for every candidate).
    std::vector<__int128> sw(Cc, 0), sa(Cc, 0), saa(Cc, 0);
    for (int ch = 0; ch < Cc; ++ch)
      for (int u = 0; u < B; ++u)
        for (int v = 0; v < B; ++v) {
          const __int128 k = wt[size_t(u) * B + v], a = A(u, v, ch);
          sw[ch] += k, sa[ch] += k * a, saa[ch] += k * a * a;
        }
    Neighbour nb[6];
    const int count = hex_neighbours(g, st, i, j, nb);
    detail::NeighbourCurves curves;
    const double inf = std::numeric_limits<double>::infinity();
    cand.resize(size_t(N) * Cc);
    for (int n = 0; n < count && !(omega == 0 && p.skip_textureless); ++n) {
      std::vector<double>& curve = curves.curve[curves.count++];
      curve.assign(hi - lo + 1, inf);
      bool loaded = false;
      for (int d = lo; d <= hi; ++d) {
        const CandidatePosition cp = robust_candidate(nb[n], d, flip);
        if (!robust_candidate_fits(cp, geo, d, w, h, limit)) continue;
        if (!loaded) working_block(nb[n].i, nb[n].j, other), loaded = true;
        const int r0 = geo.row + cp.dr, c0 = geo.col + cp.dc;
        const int32_t w00 = (16 - cp.qx) * (16 - cp.qy), w01 = cp.qx * (16 - cp.qy),
                      w10 = (16 - cp.qx) * cp.qy, w11 = cp.qx * cp.qy;
        const size_t right = Cc, down = size_t(w) * Cc;
        // The candidate block, bilinear in 1/256 steps (a zero weight's
        // sample, possibly past the block, is not read).
        for (int u = 0; u < B; ++u) {
          const int32_t* b = other.data() + (size_t(r0 + u) * w + c0) * Cc;
          int32_t* o = cand.data() + size_t(u) * B * Cc;
          for (int k = 0; k < B * Cc; ++k) {
            int32_t v = w00 * b[k];
            if (w01) v += w01 * b[k + right];
            if (w10) v += w10 * b[k + down];
            if (w11) v += w11 * b[k + down + right];
            o[k] = v;
          }
        }
        __int128 cov = 0, va = 0, vc = 0;
        for (int ch = 0; ch < Cc; ++ch) {
          Acc sc = 0, scc = 0, sac = 0;
          for (int u = 0; u < B; ++u)
            for (int v = 0; v < B; ++v) {
              const Acc k = wt[size_t(u) * B + v], a = A(u, v, ch),
                        c = cand[(size_t(u) * B + v) * Cc + ch];
              sc += k * c, scc += k * c * c, sac += k * a * c;
            }
          cov += sw[ch] * __int128(sac) - sa[ch] * __int128(sc);
          va += sw[ch] * saa[ch] - sa[ch] * sa[ch];
          vc += sw[ch] * __int128(scc) - __int128(sc) * __int128(sc);
        }
        curve[d - lo] = detail::zncc_cost(double(cov), double(va), double(vc));
      }
    }
    detail::data_term(omega, curves, lo, hi, out);
    return omega;
  }

  DisparityMap run(const EstimateHooks& hooks) const {
    // 64-bit candidate sums while 15 * N * (256 maxv)^2 < 2^63 (scc, the
    // largest); beyond, 128-bit.
    const double N = double(B) * B, top = 256.0 * double(maxv);
    const bool narrow = 15.0 * N * top * top < 9.0e18;
    const int D = robust_max_disparity(geo, st, flip, w, h, limit);
    return detail::estimate_robust(
        g.rows(), g.cols(), D, p.search,
        [&](int i, int lo, int hi, const std::function<bool(int)>& want, double* out,
            double* omega) {
          thread_local std::vector<int32_t> own, other, cand;
          for (int j = 0; j < g.cols(); ++j) {
            if (!want(j)) continue;
            double* o = out + size_t(j) * (hi - lo + 1);
            omega[j] = narrow ? data<int64_t>(i, j, lo, hi, o, own, other, cand)
                              : data<__int128>(i, j, lo, hi, o, own, other, cand);
          }
        },
        hooks);
  }
};

}  // namespace

DisparityMap estimate_disparity_robust(const LightField& s, const Stagger& st,
                                       const DisparityParams& p, const EstimateHooks& hooks) {
  return detail::with_samples(s.image, [&](const auto* samples) {
    using T = std::remove_cv_t<std::remove_pointer_t<decltype(samples)>>;
    return Estimator<T>(s, st, p, samples).run(hooks);
  });
}

}  // namespace lf::hex
