// docs/calibrate.md section 4 (lattice_refine.hpp).
#include "render/calibration/lattice_refine.hpp"

#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>
#include <complex>
#include <numbers>
#include <vector>

namespace lf::calibration {
namespace {

constexpr int kMaxCrop = 2048;

double median(std::vector<double> v) {
  if (v.empty()) return 0;
  std::nth_element(v.begin(), v.begin() + v.size() / 2, v.end());
  return v[v.size() / 2];
}

struct Point {
  long a = 0, b = 0;  // lattice indices: c0 + a e1 + b e2
  Vec predicted, measured;
  double ncc = 0;
  bool keep = true;
};

double wrap(double a) {
  return a - std::round(a);
}

}  // namespace

WindowSums window_sums(const Signal& s, Vec g1, Vec g2, int x0, int y0, int T) {
  // exp(-2 pi i G . x) = exp(-2 pi i G_x x) exp(-2 pi i G_y y): each row's
  // sums take the column factors, then one row factor, so a window costs
  // 4T complex exponentials, not 2T^2 (the window of 6 pitches that a
  // textured scene needs is 200 000 pixels at pitch 75).
  thread_local std::vector<double> win, cx[2], sx[2];
  win.resize(size_t(T));
  for (int k = 0; k < T; ++k) win[k] = hann(k, T);
  const Vec g[2] = {g1, g2};
  for (int i = 0; i < 2; ++i) {
    cx[i].resize(size_t(T)), sx[i].resize(size_t(T));
    for (int x = 0; x < T; ++x) {
      const double a = -2 * std::numbers::pi * g[i].x * (x0 + x);
      cx[i][x] = std::cos(a), sx[i][x] = std::sin(a);
    }
  }
  // Raw pointers in the loops: the sanitizer builds (-O1) call operator[].
  const double* w = win.data();
  const double *c0 = cx[0].data(), *s0 = sx[0].data(), *c1 = cx[1].data(), *s1 = sx[1].data();
  double mean = 0, wsum = 0;
  for (int y = 0; y < T; ++y) {
    const float* row = &s.v[size_t(y0 + y) * s.w + x0];
    double m = 0, ws = 0;
    for (int x = 0; x < T; ++x) m += w[x] * row[x], ws += w[x];
    mean += w[y] * m, wsum += w[y] * ws;
  }
  mean /= wsum;
  WindowSums out;
  for (int y = 0; y < T; ++y) {
    const float* row = &s.v[size_t(y0 + y) * s.w + x0];
    // v = w[x] w[y] (s - mean): the row's sums of w[x] (s - mean), times w[y].
    double energy = 0, re0 = 0, im0 = 0, re1 = 0, im1 = 0;
    for (int x = 0; x < T; ++x) {
      const double v = w[x] * (row[x] - mean);
      energy += v * v;
      re0 += v * c0[x], im0 += v * s0[x];
      re1 += v * c1[x], im1 += v * s1[x];
    }
    out.energy += w[y] * w[y] * energy;
    out.z[0] += w[y] * std::complex<double>(re0, im0) *
                std::polar(1.0, -2 * std::numbers::pi * g[0].y * (y0 + y));
    out.z[1] += w[y] * std::complex<double>(re1, im1) *
                std::polar(1.0, -2 * std::numbers::pi * g[1].y * (y0 + y));
  }
  return out;
}

namespace {

// MI p's centre from the phases of the fundamentals g1, g2 over a Hann window
// of side T about it (a few pitches: the scene averages out, the lattice's
// period does not): the pattern peaks where G . x = -phase (mod 1), and the
// predicted point is within half a pitch of it. `quality`: the normalised
// amplitude of the fundamentals, 0 (no periodic pattern) .. 1.
void measure(const Signal& s, Vec g1, Vec g2, Vec e1, Vec e2, int T, Point& p) {
  const int x0 = int(std::lround(p.predicted.x)) - T / 2,
            y0 = int(std::lround(p.predicted.y)) - T / 2;
  const WindowSums sums = window_sums(s, g1, g2, x0, y0, T);
  const Vec g[2] = {g1, g2};
  double u[2], amp = 0;
  for (int i = 0; i < 2; ++i) {
    const double phase = std::arg(sums.z[i]) / (2 * std::numbers::pi);
    u[i] = wrap(-phase - dot(g[i], p.predicted));  // G_i . (centre - predicted)
    amp += std::abs(sums.z[i]);
  }
  p.measured = p.predicted + u[0] * e1 + u[1] * e2;
  p.ncc = sums.energy > 0 ? amp / (2 * std::sqrt(sums.energy * T * T)) : 0;
}

// Weighted least squares of v = c + a E + b F over the kept points, one
// coordinate at a time (`x` picks it); false when singular.
bool fit_axis(const std::vector<Point>& pts, bool x, double out[3]) {
  double n[3][3] = {}, r[3] = {};
  for (const Point& p : pts) {
    if (!p.keep) continue;
    const double f[3] = {1, double(p.a), double(p.b)}, v = x ? p.measured.x : p.measured.y;
    for (int i = 0; i < 3; ++i) {
      for (int j = 0; j < 3; ++j) n[i][j] += f[i] * f[j];
      r[i] += f[i] * v;
    }
  }
  auto det3 = [](const double m[3][3]) {
    return m[0][0] * (m[1][1] * m[2][2] - m[1][2] * m[2][1]) -
           m[0][1] * (m[1][0] * m[2][2] - m[1][2] * m[2][0]) +
           m[0][2] * (m[1][0] * m[2][1] - m[1][1] * m[2][0]);
  };
  const double d = det3(n);
  if (!(std::fabs(d) > 1e-9)) return false;
  for (int k = 0; k < 3; ++k) {
    double m[3][3];
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) m[i][j] = j == k ? r[i] : n[i][j];
    out[k] = det3(m) / d;
  }
  return true;
}

}  // namespace

Vec refine_frequency(const Signal& s, const Vec start) {
  Vec g = start;
  const double xc = (s.w - 1) / 2.0, yc = (s.h - 1) / 2.0;
  std::vector<double> wx(size_t(s.w)), wy(size_t(s.h));
  for (int x = 0; x < s.w; ++x) wx[x] = hann(x, s.w);
  for (int y = 0; y < s.h; ++y) wy[y] = hann(y, s.h);
  double mean = 0;
  for (float v : s.v) mean += v;
  mean /= double(s.v.size());
  using C = std::complex<double>;
  for (int iteration = 0; iteration < 5; ++iteration) {
    // Z and its first and second derivatives in g, in one pass; x and y
    // relative to the image centre keep the sums well conditioned.
    struct Sums {
      C z, zx, zy, zxx, zxy, zyy;
    };
    const int rows = s.h;
    std::vector<Sums> part{size_t(rows)};
    std::vector<C> px(size_t(s.w));
    for (int x = 0; x < s.w; ++x) px[x] = std::polar(1.0, -2 * std::numbers::pi * g.x * (x - xc));
    tbb::parallel_for(0, rows, [&](int y) {
      const double dy = y - yc;
      const C py = std::polar(1.0, -2 * std::numbers::pi * g.y * dy);
      C z, zx, zy, zxx, zxy, zyy;
      const float* row = &s.v[size_t(y) * s.w];
      for (int x = 0; x < s.w; ++x) {
        const double dx = x - xc, v = wx[x] * wy[y] * (row[x] - mean);
        const C e = v * px[x];
        z += e, zx += dx * e, zxx += dx * dx * e;
      }
      zy = dy * z, zxy = dy * zx, zyy = dy * dy * z;
      part[size_t(y)] = {py * z, py * zx, py * zy, py * zxx, py * zxy, py * zyy};
    });
    Sums t{};
    for (const Sums& p : part)
      t.z += p.z, t.zx += p.zx, t.zy += p.zy, t.zxx += p.zxx, t.zxy += p.zxy, t.zyy += p.zyy;
    // dZ/dg = -2 pi i (x, y) Z-terms; |Z|^2's gradient and Hessian.
    const C k(0, -2 * std::numbers::pi);
    const C dx = k * t.zx, dy = k * t.zy, dxx = k * k * t.zxx, dxy = k * k * t.zxy,
            dyy = k * k * t.zyy;
    const double gx = 2 * std::real(std::conj(t.z) * dx), gy = 2 * std::real(std::conj(t.z) * dy);
    const double hxx = 2 * std::real(std::conj(dx) * dx + std::conj(t.z) * dxx);
    const double hxy = 2 * std::real(std::conj(dx) * dy + std::conj(t.z) * dxy);
    const double hyy = 2 * std::real(std::conj(dy) * dy + std::conj(t.z) * dyy);
    const double det = hxx * hyy - hxy * hxy;
    // Only a step towards a maximum (negative definite Hessian), at most a bin.
    if (!(det > 0 && hxx < 0)) break;
    Vec step{-(hyy * gx - hxy * gy) / det, -(hxx * gy - hxy * gx) / det};
    const double bin = 1.0 / std::max(s.w, s.h), len = norm(step);
    if (len > bin) step = (bin / len) * step;
    g = g + step;
    if (len < 1e-4 * bin) break;
  }
  // The spectral peak is within a bin of the lattice's frequency: a maximum
  // farther away belongs to the scene.
  return norm(g - start) <= 1.0 / std::min(s.w, s.h) ? g : start;
}

Vec lattice_offset(const Signal& s, Vec g1, Vec g2) {
  const int w = std::min(s.w, kMaxCrop), h = std::min(s.h, kMaxCrop);
  const int x0 = (s.w - w) / 2, y0 = (s.h - h) / 2;
  double re[2] = {}, im[2] = {};
  const Vec g[2] = {g1, g2};
  for (int y = 0; y < h; ++y) {
    const double wy = hann(y, h);
    for (int x = 0; x < w; ++x) {
      const double wx = hann(x, w);
      const double v = wx * wy * s.at(x0 + x, y0 + y);
      for (int i = 0; i < 2; ++i) {
        const double a = -2 * std::numbers::pi * (g[i].x * (x0 + x) + g[i].y * (y0 + y));
        re[i] += v * std::cos(a), im[i] += v * std::sin(a);
      }
    }
  }
  // s ~ sum cos(2 pi G . (x - c0)) peaks on the lens centres, so the sum's
  // phase is -G . c0: solve G_i . c0 = -phase_i for c0.
  const double p1 = -std::atan2(im[0], re[0]) / (2 * std::numbers::pi),
               p2 = -std::atan2(im[1], re[1]) / (2 * std::numbers::pi);
  Vec e1, e2;
  dual_basis(g1, g2, e1, e2);  // the dual of the dual: c0 = p1 E1 + p2 E2
  return p1 * e1 + p2 * e2;
}

bool refine_lattice(const Signal& s, Vec c0, Vec e1, Vec e2, double window_pitches,
                    LatticeFit& out) {
  Vec g1, g2;
  for (int round = 0; round < 3; ++round) {
    const int T = std::max(8, int(std::lround(window_pitches * std::max(norm(e1), norm(e2)))));
    const int margin = T / 2 + 1;
    dual_basis(e1, e2, g1, g2);
    // Every lattice point whose window lies inside the image.
    long lo[2] = {1L << 40, 1L << 40}, hi[2] = {-(1L << 40), -(1L << 40)};
    for (const Vec corner :
         {Vec{0, 0}, Vec{double(s.w), 0}, Vec{0, double(s.h)}, Vec{double(s.w), double(s.h)}}) {
      const Vec d = corner - c0;
      const double a = dot(g1, d), b = dot(g2, d);
      lo[0] = std::min(lo[0], long(std::floor(a))), hi[0] = std::max(hi[0], long(std::ceil(a)));
      lo[1] = std::min(lo[1], long(std::floor(b))), hi[1] = std::max(hi[1], long(std::ceil(b)));
    }
    std::vector<Point> pts;
    for (long a = lo[0]; a <= hi[0]; ++a)
      for (long b = lo[1]; b <= hi[1]; ++b) {
        const Vec p = c0 + double(a) * e1 + double(b) * e2;
        if (p.x < margin || p.y < margin || p.x > s.w - 1 - margin || p.y > s.h - 1 - margin)
          continue;
        Point q;
        q.a = a, q.b = b, q.predicted = p;
        pts.push_back(q);
      }
    if (pts.size() < 6) return false;
    tbb::parallel_for(size_t(0), pts.size(),
                      [&](size_t k) { measure(s, g1, g2, e1, e2, T, pts[k]); });
    std::vector<double> nccs;
    for (const Point& p : pts) nccs.push_back(p.ncc);
    const double typical = median(nccs);
    for (Point& p : pts) p.keep = p.ncc >= std::max(0.02, 0.5 * typical);
    // Robust least squares: drop the points far off the fitted lattice.
    double fx[3], fy[3];
    for (int pass = 0; pass < 4; ++pass) {
      if (std::count_if(pts.begin(), pts.end(), [](const Point& p) { return p.keep; }) < 6)
        return false;
      if (!fit_axis(pts, true, fx) || !fit_axis(pts, false, fy)) return false;
      std::vector<double> res;
      for (Point& p : pts)
        if (p.keep)
          res.push_back(norm(p.measured - Vec{fx[0] + p.a * fx[1] + p.b * fx[2],
                                              fy[0] + p.a * fy[1] + p.b * fy[2]}));
      const double cut = std::max(1.0, 3 * 1.4826 * median(res));
      for (Point& p : pts)
        if (p.keep)
          p.keep = norm(p.measured - Vec{fx[0] + p.a * fx[1] + p.b * fx[2],
                                         fy[0] + p.a * fy[1] + p.b * fy[2]}) <= cut;
    }
    c0 = {fx[0], fy[0]}, e1 = {fx[1], fy[1]}, e2 = {fx[2], fy[2]};
    double sq = 0;
    int kept = 0;
    for (const Point& p : pts)
      if (p.keep)
        sq += std::pow(norm(p.measured - (c0 + double(p.a) * e1 + double(p.b) * e2)), 2), ++kept;
    out.c0 = c0, out.e1 = e1, out.e2 = e2;
    out.residual = std::sqrt(sq / std::max(1, kept));
    out.similarity = typical;
    out.measured = int(pts.size());
    out.kept = kept;
  }
  return true;
}

}  // namespace lf::calibration
