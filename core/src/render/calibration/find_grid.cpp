// lfview calibrate: docs/calibrate.md, sections 1 to 6 in order.
#include "lfview/render/find_grid.hpp"

#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <vector>

#include "lfview/render/algorithms.hpp"
#include "lfview/render/hex_raster.hpp"
#include "lfview/render/lattice.hpp"
#include "lfview/render/mi_stack.hpp"
#include "lfview/util/error.hpp"
#include "lfview/util/format.hpp"

namespace lf {
namespace {

constexpr double kPi = 3.14159265358979323846;

struct Signal {
  int w = 0, h = 0;
  std::vector<float> v;
  float at(int x, int y) const { return v[size_t(y) * w + x]; }
};

// Section 1: the mean of the colour channels.
Signal signal_of(const Image& im) {
  Signal s;
  s.w = im.width(), s.h = im.height();
  s.v.resize(size_t(s.w) * s.h);
  const int C = im.channels(), colour = C == 2 || C == 4 ? C - 1 : C;
  tbb::parallel_for(0, s.h, [&](int y) {
    for (int x = 0; x < s.w; ++x) {
      double sum = 0;
      for (int c = 0; c < colour; ++c) sum += im.get(x, y, c);
      s.v[size_t(y) * s.w + x] = float(sum / colour);
    }
  });
  return s;
}

// Section 2: the autocorrelation of the strips' mean profiles along one axis
// (strips of 256 lines across it, so that a turned grid does not smear),
// normalised and averaged over the strips, for lags 0..last.
std::vector<double> profile_autocorrelation(const Signal& s, bool along_x, int last) {
  const int n = along_x ? s.w : s.h, across = along_x ? s.h : s.w;
  const int strip = std::min(128, across), strips = std::max(1, across / strip);
  std::vector<double> total(size_t(last) + 1, 0.0);
  std::vector<std::vector<double>> parts(static_cast<size_t>(strips));
  tbb::parallel_for(0, strips, [&](int k) {
    std::vector<double> p(size_t(n), 0.0);
    for (int a = k * strip; a < (k + 1) * strip; ++a)
      for (int b = 0; b < n; ++b) p[b] += along_x ? s.at(b, a) : s.at(a, b);
    double mean = std::accumulate(p.begin(), p.end(), 0.0) / n;
    for (double& v : p) v -= mean;
    std::vector<double> a(size_t(last) + 1, 0.0);
    for (int L = 0; L <= last; ++L) {
      double sum = 0;
      for (int b = 0; b + L < n; ++b) sum += p[b] * p[b + L];
      a[L] = sum / (n - L);
    }
    const double a0 = a[0];
    if (a0 > 0)
      for (double& v : a) v /= a0;
    parts[k] = std::move(a);
  });
  for (const auto& a : parts)
    for (int L = 0; L <= last; ++L) total[L] += a[L] / strips;
  return total;
}

// The period along one axis, or 0 when there is none: among the peaks after
// the first minimum, the one whose multiples stay correlated (the scene
// repeats between neighbouring micro images too, at the pitch less the
// disparity, but not over many of them; the lenses' rims do), refined by a
// line through its multiples' peaks.
double period(const Signal& s, bool along_x, double& peak) {
  const int n = along_x ? s.w : s.h;
  const int last = std::max(8, std::min(n * 2 / 3, 2400));
  const std::vector<double> a = profile_autocorrelation(s, along_x, last);
  int first_min = -1;
  for (int L = 1; L < std::min(last, 400); ++L)
    if (a[L] <= a[L - 1] && a[L] <= a[L + 1]) {
      first_min = L;
      break;
    }
  peak = 0;
  if (first_min < 0) return 0;
  // Every peak's score; the period is the smallest lag scoring nearly the
  // best (a multiple of the period scores as well as the period).
  std::vector<std::pair<int, double>> scored;
  double best_score = -1;
  for (int L = first_min + 1; L < std::min(last, 400); ++L) {
    if (!(a[L] >= a[L - 1] && a[L] >= a[L + 1]) || a[L] < 0.05) continue;
    double score = 0;
    int count = 0;
    for (int k = 1; k <= 6; ++k, ++count) {
      // The best value near k L: the first peak may sit a few pixels off the
      // period (where the scene's repetition merges with it), so allow for
      // k times that, up to 0.4 L.
      const int reach = std::min(int(0.4 * L), std::max(k, int(std::ceil(0.12 * k * L))));
      if (k * L + reach >= last) break;
      double v = -1;
      for (int d = -reach; d <= reach; ++d) v = std::max(v, a[size_t(k * L + d)]);
      score += v;
    }
    if (count < 3) continue;  // too few multiples inside the image to tell
    scored.push_back({L, score / count});
    best_score = std::max(best_score, score / count);
  }
  if (best_score < 0.05) return 0;
  double best = 0;
  for (const auto& [L, score] : scored)
    if (score >= 0.85 * best_score) {
      best = L;
      break;
    }
  peak = best_score;
  // Refine: the parabola's peak near each multiple k = 2..12 (the first peak
  // may be pulled off), and the least-squares slope through the origin.
  double num = 0, den = 0;
  for (int k = 2; k <= 12; ++k) {
    const int reach = std::min(int(0.4 * best), std::max(2, int(std::ceil(0.12 * k * best))));
    const int at = int(std::lround(k * best));
    if (at + reach + 1 >= last) break;
    int top = at;
    for (int d = -reach; d <= reach; ++d)
      if (at + d > 0 && a[at + d] > a[top]) top = at + d;
    const double l = a[top - 1], m = a[top], r = a[top + 1], q = l - 2 * m + r;
    const double x = top + (q < 0 ? 0.5 * (l - r) / q : 0.0);
    num += k * x, den += double(k) * k;
    best = num / den;  // the estimate so far guides the next multiple
  }
  return best;
}

struct Vec {
  double x = 0, y = 0;
};
Vec operator+(Vec a, Vec b) {
  return {a.x + b.x, a.y + b.y};
}
Vec operator*(double k, Vec a) {
  return {k * a.x, k * a.y};
}
double norm(Vec a) {
  return std::hypot(a.x, a.y);
}

// Section 4: the lattice from the phase of its fundamental frequencies.
// Reciprocal vectors G1, G2 of the basis E1, E2 (Gi . Ej = 1 if i == j, else 0).
void reciprocal(Vec e1, Vec e2, Vec& g1, Vec& g2) {
  const double det = e1.x * e2.y - e1.y * e2.x;
  g1 = {e2.y / det, -e2.x / det};
  g2 = {-e1.y / det, e1.x / det};
}

struct TilePhase {
  Vec q;            // the tile's centre
  double phase[2];  // cycles, in (-0.5, 0.5]
  double weight;    // |z| over the window's energy: how periodic the tile is
  double amp[2];    // the same per frequency
  int tx, ty;       // the tile's place in the tile grid
};

// Sum of w(x) s(x) exp(-2 pi i G.x) over one tile (a Hann window w).
void tile_phase(const Signal& s, int x0, int y0, int T, const Vec g[2], TilePhase& out) {
  std::vector<double> win(static_cast<size_t>(T));
  for (int k = 0; k < T; ++k) win[k] = 0.5 - 0.5 * std::cos(2 * kPi * (k + 0.5) / T);
  double mean = 0, wsum = 0;
  for (int y = 0; y < T; ++y)
    for (int x = 0; x < T; ++x) {
      const double w = win[x] * win[y];
      mean += w * s.at(x0 + x, y0 + y), wsum += w;
    }
  mean /= wsum;
  double energy = 0;
  double re[2] = {}, im[2] = {};
  for (int y = 0; y < T; ++y)
    for (int x = 0; x < T; ++x) {
      const double w = win[x] * win[y], v = w * (s.at(x0 + x, y0 + y) - mean);
      energy += v * v;
      for (int i = 0; i < 2; ++i) {
        const double a = -2 * kPi * (g[i].x * (x0 + x) + g[i].y * (y0 + y));
        re[i] += v * std::cos(a), im[i] += v * std::sin(a);
      }
    }
  out.q = {x0 + T / 2.0, y0 + T / 2.0};
  double amp = 0;
  for (int i = 0; i < 2; ++i) {
    out.phase[i] = std::atan2(im[i], re[i]) / (2 * kPi);
    const double a = std::hypot(re[i], im[i]);
    out.amp[i] = energy > 0 ? a / std::sqrt(energy * T * T) : 0;
    amp += a;
  }
  out.weight = energy > 0 ? amp / std::sqrt(energy * T * T) : 0;
}

double wrap(double a) {
  return a - std::round(a);
}

struct PhaseFit {
  Vec c0, e1, e2;
  double residual = 0;   // RMS of the tiles' phases against the planes, in pixels
  double coherence = 0;  // mean tile weight
  int tiles = 0;
};

// Phases of every tile, unwrapped outwards from the centre tile, and planes
// phase = a + b . q fitted by weighted least squares; the slopes correct G.
// Tiles of `pitches` pitches every `step_pitches` pitches. `predicted`:
// unwrap each tile's phase against the planes of `out` (a lattice already
// close), else breadth first from the centre tile (a first guess).
bool phase_fit(const Signal& s, Vec e1, Vec e2, double pitches, double step_pitches, bool predicted,
               PhaseFit& out) {
  const double big = std::max(norm(e1), norm(e2));
  const int T = int(std::lround(pitches * big));
  const int step = std::max(1, int(std::lround(step_pitches * big)));
  if (T < 8 || T > s.w || T > s.h) return false;
  const int nx = (s.w - T) / step + 1, ny = (s.h - T) / step + 1;
  Vec g[2];
  reciprocal(e1, e2, g[0], g[1]);
  double prior[2] = {};  // a close lattice's phases at 0: -G . c0
  if (predicted)
    for (int i = 0; i < 2; ++i) prior[i] = -(g[i].x * out.c0.x + g[i].y * out.c0.y);
  std::vector<double> keep;  // per tile and frequency: 1, or 0 once rejected
  for (int round = 0; round < (predicted ? 3 : 5); ++round) {
    std::vector<TilePhase> tiles(size_t(nx) * ny);
    const int mx = (s.w - ((nx - 1) * step + T)) / 2, my = (s.h - ((ny - 1) * step + T)) / 2;
    tbb::parallel_for(0, ny, [&](int ty) {
      for (int tx = 0; tx < nx; ++tx) {
        TilePhase& t = tiles[size_t(ty) * nx + tx];
        tile_phase(s, mx + tx * step, my + ty * step, T, g, t);
        t.tx = tx, t.ty = ty;
      }
    });
    std::vector<double> unwrapped(tiles.size() * 2);
    if (predicted) {
      for (size_t k = 0; k < tiles.size(); ++k)
        for (int i = 0; i < 2; ++i)
          unwrapped[k * 2 + i] = prior[i] + wrap(tiles[k].phase[i] - prior[i]);
    } else {
      // Breadth first from the centre tile, each from the one that reached it.
      std::vector<char> done(tiles.size(), 0);
      std::vector<size_t> queue{size_t(ny / 2) * nx + nx / 2};
      done[queue[0]] = 1;
      for (int i = 0; i < 2; ++i) unwrapped[queue[0] * 2 + i] = tiles[queue[0]].phase[i];
      for (size_t k = 0; k < queue.size(); ++k) {
        const TilePhase& a = tiles[queue[k]];
        const int dx[4] = {1, -1, 0, 0}, dy[4] = {0, 0, 1, -1};
        for (int n = 0; n < 4; ++n) {
          const int x = a.tx + dx[n], y = a.ty + dy[n];
          if (x < 0 || y < 0 || x >= nx || y >= ny) continue;
          const size_t b = size_t(y) * nx + x;
          if (done[b]) continue;
          done[b] = 1;
          for (int i = 0; i < 2; ++i) {
            const double from = unwrapped[queue[k] * 2 + i];
            unwrapped[b * 2 + i] = from + wrap(tiles[b].phase[i] - from);
          }
          queue.push_back(b);
        }
      }
    }
    // Weighted planes, one per frequency.
    double plane[2][3];
    double wmean = 0;
    for (const TilePhase& t : tiles) wmean += t.weight;
    wmean /= tiles.size();
    if (keep.size() != tiles.size() * 2) keep.assign(tiles.size() * 2, 1.0);
    for (int i = 0; i < 2; ++i) {
      double n[3][3] = {}, r[3] = {};
      for (size_t k = 0; k < tiles.size(); ++k) {
        const double w = tiles[k].amp[i] * tiles[k].amp[i] * keep[k * 2 + i];
        const double f[3] = {1, tiles[k].q.x, tiles[k].q.y};
        for (int a = 0; a < 3; ++a) {
          for (int b = 0; b < 3; ++b) n[a][b] += w * f[a] * f[b];
          r[a] += w * f[a] * unwrapped[k * 2 + i];
        }
      }
      auto det3 = [](double m[3][3]) {
        return m[0][0] * (m[1][1] * m[2][2] - m[1][2] * m[2][1]) -
               m[0][1] * (m[1][0] * m[2][2] - m[1][2] * m[2][0]) +
               m[0][2] * (m[1][0] * m[2][1] - m[1][1] * m[2][0]);
      };
      const double d = det3(n);
      if (!(std::fabs(d) > 0)) return false;
      for (int k = 0; k < 3; ++k) {
        double m[3][3];
        for (int a = 0; a < 3; ++a)
          for (int b = 0; b < 3; ++b) m[a][b] = b == k ? r[a] : n[a][b];
        plane[i][k] = det3(m) / d;
      }
    }
    for (int i = 0; i < 2; ++i) g[i] = {g[i].x + plane[i][1], g[i].y + plane[i][2]};
    // With the corrected frequencies the phases are flat: the next prediction.
    for (int i = 0; i < 2; ++i) prior[i] = plane[i][0];
    // The basis of the corrected reciprocal vectors, and the centre: G_i . c0
    // = -phase_i(0) (mod 1), the fundamental peaking on the lenses.
    const double det = g[0].x * g[1].y - g[0].y * g[1].x;
    out.e1 = {g[1].y / det, -g[1].x / det};
    out.e2 = {-g[0].y / det, g[0].x / det};
    const double u1 = -plane[0][0], u2 = -plane[1][0];
    out.c0 = double(u1) * out.e1 + double(u2) * out.e2;
    double sq = 0, wsq = 0;
    for (int i = 0; i < 2; ++i) {
      std::vector<double> res(tiles.size());
      for (size_t k = 0; k < tiles.size(); ++k)
        res[k] = unwrapped[k * 2 + i] -
                 (plane[i][0] + plane[i][1] * tiles[k].q.x + plane[i][2] * tiles[k].q.y);
      std::vector<double> mag;
      for (size_t k = 0; k < tiles.size(); ++k)
        if (keep[k * 2 + i] > 0) mag.push_back(std::fabs(res[k]));
      std::nth_element(mag.begin(), mag.begin() + mag.size() / 2, mag.end());
      const double cut = std::max(0.08, 3 * mag[mag.size() / 2]);
      const double pitch = i == 0 ? norm(out.e1) : norm(out.e2);
      for (size_t k = 0; k < tiles.size(); ++k) {
        // Tiles the scene pulls off the planes are dropped from the next round.
        keep[k * 2 + i] = std::fabs(res[k]) <= cut ? 1.0 : 0.0;
        const double w = tiles[k].amp[i] * tiles[k].amp[i] * keep[k * 2 + i];
        sq += w * std::pow(res[k] * pitch, 2);
        wsq += w;
      }
    }
    out.residual = wsq > 0 ? std::sqrt(sq / wsq) : 0;
    out.coherence = wmean;
    out.tiles = int(tiles.size());
  }
  return true;
}

}  // namespace

double seam_ratio(const ImageF& im, const LensletGrid& g, int P) {
  // The cell of each output pixel: x / P on rectangular grids, the owner on
  // hexagonal ones (transposed for staggered columns).
  const bool hex = g.hexagonal(), tr = stack_transposed(g);
  const HexRaster R = hex ? HexRaster::of(g, P) : HexRaster(1, 1, 1, 0, P);
  auto cell = [&](int x, int y) -> long {
    if (!hex) return long(y / P) * 65536 + x / P;
    const auto [i, j] = tr ? R.owner(y, x) : R.owner(x, y);
    return long(i) * 65536 + j;
  };
  double border = 0, inside = 0;
  long nb = 0, ni = 0;
  const int C = std::min(3, im.channels);
  auto step = [&](int x0, int y0, int x1, int y1) {
    double d = 0;
    for (int c = 0; c < C; ++c) d += std::fabs(im.at(x1, y1, c) - im.at(x0, y0, c));
    (cell(x0, y0) != cell(x1, y1) ? (++nb, border) : (++ni, inside)) += d;
  };
  for (int y = 0; y < im.height; ++y)
    for (int x = 0; x + 1 < im.width; ++x) step(x, y, x + 1, y);
  for (int y = 0; y + 1 < im.height; ++y)
    for (int x = 0; x < im.width; ++x) step(x, y, x, y + 1);
  return nb && ni && inside > 0 ? (border / nb) / (inside / ni) : 1.0;
}

GridFinding find_grid(const Image& image, const Image* white, const std::string& source) {
  const Signal s = signal_of(white ? *white : image);
  const std::string none = source +
                           ": no periodic structure: not a lenslet image, or a flat one "
                           "(calibrate needs the gaps or rims between micro images)";
  if (s.w < 16 || s.h < 16) throw InputError(source + ": too small to find a grid in");
  GridFinding out;
  double peak_x = 0, peak_y = 0;
  const double lx = period(s, true, peak_x), ly = period(s, false, peak_y);
  if (lx <= 0 || ly <= 0) throw InputError(none);
  out.period_x = lx, out.period_y = ly;
  // Section 3: the hypotheses through the first phase fit. A hexagonal grid
  // projects to half its pitch along the staggered lines when its profile's
  // second harmonic wins, to the pitch itself when the first does: both are
  // tried, for rows and for columns.
  struct Hypothesis {
    bool hex, rows;
    Vec e1, e2;
    PhaseFit fit;
    bool ok = false;
  };
  Hypothesis hs[5] = {{false, true, {lx, 0}, {0, ly}},
                      {true, true, {2 * lx, 0}, {lx, ly}},
                      {true, true, {lx, 0}, {lx / 2, ly}},
                      {true, false, {0, 2 * ly}, {lx, ly}},
                      {true, false, {0, ly}, {lx, ly / 2}}};
  for (Hypothesis& h : hs) h.ok = phase_fit(s, h.e1, h.e2, 6, 6, false, h.fit);
  // Among the hexagonal ones a finer lattice containing the true one is as
  // coherent as the true one: the coarsest (largest cell) within 3/4 of the
  // most coherent is the lattice.
  double most = 0;
  for (int k = 1; k < 5; ++k)
    if (hs[k].ok) most = std::max(most, hs[k].fit.coherence);
  int best_hex = -1;
  auto area = [](const Hypothesis& h) { return std::fabs(h.e1.x * h.e2.y - h.e1.y * h.e2.x); };
  for (int k = 1; k < 5; ++k)
    if (hs[k].ok && hs[k].fit.coherence >= 0.75 * most &&
        (best_hex < 0 || area(hs[k]) > area(hs[best_hex])))
      best_hex = k;
  if (!hs[0].ok && best_hex < 0) throw InputError(none);
  // The rectangular hypothesis on a hexagonal image can be a finer lattice
  // containing the true one (all its frequencies genuine, so coherent); a
  // hexagonal one on a rectangular image has a frequency that is not the
  // lattice's and about half the coherence. So hexagonal wins above 3/4.
  const bool hex =
      best_hex >= 0 && (!hs[0].ok || hs[best_hex].fit.coherence > 0.75 * hs[0].fit.coherence);
  const Hypothesis& chosen = hex ? hs[best_hex] : hs[0];
  const bool rows = chosen.rows;
  // Section 4: the dense fit, small tiles every pitch, from the first one.
  PhaseFit pf = chosen.fit;
  if (!phase_fit(s, pf.e1, pf.e2, 3, 1, true, pf)) pf = chosen.fit;
  if (pf.tiles < 4) throw InputError(none);
  Vec e1 = pf.e1, e2 = pf.e2;
  // The lattice centre nearest the image's centre.
  Vec c0 = pf.c0;
  {
    Vec g1, g2;
    reciprocal(e1, e2, g1, g2);
    const Vec mid{s.w / 2.0 - c0.x, s.h / 2.0 - c0.y};
    c0 = c0 + double(std::lround(g1.x * mid.x + g1.y * mid.y)) * e1 +
         double(std::lround(g2.x * mid.x + g2.y * mid.y)) * e2;
  }
  out.residual = pf.residual;
  out.kept = pf.tiles;
  out.confidence = std::min(1.0, 2 * pf.coherence) * std::min(1.0, 4 * peak_x);
  if (pf.coherence < 0.05) throw InputError(none);
  // The shortest basis of the fitted lattice (Gauss's reduction): the fit
  // may settle on a longer, skewed pair spanning the same lattice.
  for (int round = 0; round < 16; ++round) {
    if (norm(e2) < norm(e1)) std::swap(e1, e2);
    const double t = std::round((e1.x * e2.x + e1.y * e2.y) / (e1.x * e1.x + e1.y * e1.y));
    if (t == 0) break;
    e2 = e2 + (-t) * e1;
  }
  // Along the staggered lines: the shortest vector nearest the lines' axis.
  if (hex) {
    const Vec third = e1 + (-1.0) * e2, fourth = e1 + e2;
    Vec best = e1;
    for (const Vec v : {e1, e2, third, fourth}) {
      if (norm(v) > 1.05 * norm(e1)) continue;
      const double off = rows ? std::fabs(v.y) / norm(v) : std::fabs(v.x) / norm(v);
      const double best_off =
          rows ? std::fabs(best.y) / norm(best) : std::fabs(best.x) / norm(best);
      if (off < best_off) best = v;
    }
    if (rows ? best.x < 0 : best.y < 0) best = -1.0 * best;
    const Vec other = (std::fabs(best.x - e1.x) + std::fabs(best.y - e1.y) < 1e-9) ? e2 : e1;
    e1 = best;
    e2 = other;
  } else {
    // Rectangular: E1 along x, E2 along y.
    if (std::fabs(e1.x) < std::fabs(e2.x)) std::swap(e1, e2);
    if (e1.x < 0) e1 = -1.0 * e1;
    if (e2.y < 0) e2 = -1.0 * e2;
  }
  // Section 5: the camera.
  Lattice l;
  l.layout = hex ? GridLayout::Hexagonal : GridLayout::Rectangular;
  l.stagger = rows ? Stagger::Rows : Stagger::Columns;
  const double along = norm(e1), normal = std::fabs(e1.x * e2.y - e1.y * e2.x) / along;
  double angle = 0;
  if (!hex || rows) {
    angle = std::atan2(e1.y, e1.x) * 180 / kPi;
    l.pitch_x = along, l.pitch_y = normal;
  } else {
    angle = std::atan2(-e1.x, e1.y) * 180 / kPi;
    l.pitch_x = normal, l.pitch_y = along;
  }
  l.rotation = std::fabs(angle) < 0.02 ? 0 : angle;
  l.centre = {c0.x, c0.y};
  l.flip = false;
  out.camera = lattice_camera(l, image.width(), image.height(), source);
  // Section 6: flip by the seams of SSP both ways.
  LightField lf;
  lf.image = image;
  lf.grid = LensletGrid(image.width(), image.height(), out.camera.grid);
  attach_mi_stack(lf);
  const int P = std::max(3, floor_to_odd(std::min(lf.grid.mi_width(), lf.grid.mi_height()) / 5.0));
  RenderSettings rs;
  rs.algorithm = Algorithm::SSP;
  rs.patch = P;
  lf.flip = false;
  out.seam_plain = seam_ratio(render(lf, rs), lf.grid, P);
  lf.flip = true;
  out.seam_flipped = seam_ratio(render(lf, rs), lf.grid, P);
  out.camera.flip = out.seam_flipped < out.seam_plain;
  const double hi = std::max(out.seam_plain, out.seam_flipped),
               lo = std::max(1e-9, std::min(out.seam_plain, out.seam_flipped));
  out.confidence *= std::min(1.0, (hi / lo - 1) * 2);
  return out;
}

}  // namespace lf
