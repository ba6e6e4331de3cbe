// docs/robust-estimator.md sections 2-5, the parts both implementations share.
#include "render/disparity_robust_common.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace lf::detail {
namespace {

constexpr double kP1 = 0.03, kP2 = 0.25;  // section 4
constexpr double kInf = std::numeric_limits<double>::infinity();

}  // namespace

double zncc_cost(__int128 cov, __int128 va, __int128 vc) {
  if (va == 0 || vc == 0) return 0.5;
  const double rho = double(cov) / (std::sqrt(double(va)) * std::sqrt(double(vc)));
  return (1.0 - rho) / 2.0;
}

double texture_weight(__int128 va, int64_t n, int colour_channels, int64_t maxv) {
  const double s = std::sqrt(double(va) / (double(n) * double(n) * colour_channels)) / double(maxv);
  return std::clamp((s - 0.01) / 0.01, 0.0, 1.0);
}

void data_term(double omega, const NeighbourCurves& curves, int D, double* out) {
  for (int d = 0; d <= D; ++d) {
    if (omega == 0) {
      out[d] = 0;
      continue;
    }
    double sum = 0;
    int defined = 0;
    for (int n = 0; n < curves.count; ++n)
      if (curves.curve[n][d] != kInf) sum += curves.curve[n][d], ++defined;
    out[d] = omega * (defined ? sum / defined : 1.0);
  }
}

DisparityMap aggregate_robust(int rows, int cols, int D, const std::vector<double>& data,
                              const std::vector<double>& omega) {
  const int n = D + 1;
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
            if (d < D) m = std::min(m, lq[d + 1] + kP1);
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
  for (size_t p = 0; p < mis; ++p) {
    const double* s = &S[p * n];
    int K = 0;
    for (int d = 1; d < n; ++d)
      if (s[d] < s[K]) K = d;  // strict: ties keep the smaller d
    out.k[p] = K;
    double ks = K;
    if (K > 0 && K < D) {
      const double a = s[K - 1], b = s[K], c = s[K + 1], den = a - 2 * b + c;
      if (den > 0) ks = K + std::clamp((a - c) / (2 * den), -0.5, 0.5);
    }
    out.subpixel[p] = ks;
    double s2 = kInf;
    for (int d = 0; d < n; ++d)
      if (std::abs(d - K) >= 2) s2 = std::min(s2, s[d]);
    out.confidence[p] =
        s2 != kInf && s2 > 0 ? omega[p] * std::clamp(1.0 - s[K] / s2, 0.0, 1.0) : 0.0;
  }
  return out;
}

}  // namespace lf::detail
