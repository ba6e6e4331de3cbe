// docs/calibrate.md sections 2 and 3: spectral peaks and the reciprocal basis.
#include "render/calibration/lattice_spectrum.hpp"

#include <fftw3.h>

#include <algorithm>
#include <cmath>
#include <mutex>

namespace lf::calibration {
namespace {

constexpr int kMaxCrop = 2048;  // the lattice is global: a central crop suffices
constexpr double kMinPeriod = 6, kMaxPeriod = 400;
constexpr double kMinRelativePower = 0.02;  // of the strongest peak, for a finer lattice

// FFTW's planner is not thread-safe (its execution is).
std::mutex& planner_mutex() {
  static std::mutex m;
  return m;
}

struct Spectrum {
  int w = 0, h = 0;           // the crop
  std::vector<double> power;  // h rows x (w / 2 + 1)
  // |F|^2 at integer frequency (u, v), any sign (the spectrum of a real
  // signal is symmetric about 0).
  double at(int u, int v) const {
    if (u < 0) u = -u, v = -v;
    v = ((v % h) + h) % h;
    return power[size_t(v) * (w / 2 + 1) + u];
  }
};

Spectrum spectrum_of(const Signal& s) {
  Spectrum sp;
  sp.w = std::min(s.w, kMaxCrop) & ~1, sp.h = std::min(s.h, kMaxCrop) & ~1;
  const int x0 = (s.w - sp.w) / 2, y0 = (s.h - sp.h) / 2, half = sp.w / 2 + 1;
  double* in = fftw_alloc_real(size_t(sp.w) * sp.h);
  fftw_complex* out = fftw_alloc_complex(size_t(half) * sp.h);
  fftw_plan plan;
  {
    std::lock_guard<std::mutex> lock(planner_mutex());
    plan = fftw_plan_dft_r2c_2d(sp.h, sp.w, in, out, FFTW_ESTIMATE);
  }
  double mean = 0;
  for (int y = 0; y < sp.h; ++y)
    for (int x = 0; x < sp.w; ++x) mean += s.at(x0 + x, y0 + y);
  mean /= double(sp.w) * sp.h;
  // A Hann window in both directions: the crop's borders leak no energy.
  std::vector<double> wx(size_t(sp.w)), wy(size_t(sp.h));
  for (int x = 0; x < sp.w; ++x) wx[x] = hann(x, sp.w);
  for (int y = 0; y < sp.h; ++y) wy[y] = hann(y, sp.h);
  for (int y = 0; y < sp.h; ++y)
    for (int x = 0; x < sp.w; ++x)
      in[size_t(y) * sp.w + x] = (s.at(x0 + x, y0 + y) - mean) * wx[x] * wy[y];
  fftw_execute(plan);
  sp.power.resize(size_t(half) * sp.h);
  for (size_t k = 0; k < sp.power.size(); ++k)
    sp.power[k] = out[k][0] * out[k][0] + out[k][1] * out[k][1];
  {
    std::lock_guard<std::mutex> lock(planner_mutex());
    fftw_destroy_plan(plan);
  }
  fftw_free(in);
  fftw_free(out);
  return sp;
}

// The peak's offset from its bin along one axis: the parabola through the
// logarithms of three powers (a Hann window's peak is close to a Gaussian).
double sub_bin(double l, double m, double r) {
  const double a = std::log(std::max(l, 1e-300)), b = std::log(std::max(m, 1e-300)),
               c = std::log(std::max(r, 1e-300));
  const double q = a - 2 * b + c;
  return q < 0 ? std::clamp(0.5 * (a - c) / q, -0.5, 0.5) : 0.0;
}

// One of each +-f pair: the half plane x > 0, or x == 0 and y > 0.
Vec canonical(Vec f) {
  return f.x < 0 || (f.x == 0 && f.y < 0) ? -1.0 * f : f;
}

}  // namespace

std::vector<SpectralPeak> spectral_peaks(const Signal& s) {
  std::vector<SpectralPeak> peaks;
  if (s.w < 16 || s.h < 16) return peaks;
  const Spectrum sp = spectrum_of(s);
  const double longest = std::min(kMaxPeriod, std::min(sp.w, sp.h) / 3.0);
  const double fmin = 1 / longest, fmax = 1 / kMinPeriod;
  struct Bin {
    int u, v;
    double p;
  };
  std::vector<Bin> maxima;
  for (int v = -sp.h / 2 + 1; v < sp.h / 2; ++v)
    for (int u = 0; u < sp.w / 2; ++u) {
      if (u == 0 && v <= 0) continue;
      const double f = std::hypot(double(u) / sp.w, double(v) / sp.h);
      if (f < fmin || f > fmax) continue;
      const double p = sp.at(u, v);
      bool top = p > 0;
      for (int dv = -1; top && dv <= 1; ++dv)
        for (int du = -1; top && du <= 1; ++du)
          if ((du || dv) && sp.at(u + du, v + dv) >= p) top = false;
      if (top) maxima.push_back({u, v, p});
    }
  std::sort(maxima.begin(), maxima.end(), [](const Bin& a, const Bin& b) { return a.p > b.p; });
  if (maxima.size() > 64) maxima.resize(64);
  for (const Bin& b : maxima) {
    // The background: the median of the ring 4 to 6 bins away.
    std::vector<double> ring;
    for (int dv = -6; dv <= 6; ++dv)
      for (int du = -6; du <= 6; ++du)
        if (std::max(std::abs(du), std::abs(dv)) >= 4) ring.push_back(sp.at(b.u + du, b.v + dv));
    std::nth_element(ring.begin(), ring.begin() + ring.size() / 2, ring.end());
    const double background = ring[ring.size() / 2];
    const double prominence = background > 0 ? b.p / background : 1e9;
    if (prominence < kMinProminence) continue;
    const double du = sub_bin(sp.at(b.u - 1, b.v), b.p, sp.at(b.u + 1, b.v));
    const double dv = sub_bin(sp.at(b.u, b.v - 1), b.p, sp.at(b.u, b.v + 1));
    peaks.push_back({canonical({(b.u + du) / sp.w, (b.v + dv) / sp.h}), b.p, prominence,
                     1.0 / std::min(sp.w, sp.h)});
  }
  return peaks;
}

bool reciprocal_basis(const std::vector<SpectralPeak>& peaks, Vec& g1, Vec& g2) {
  if (peaks.size() < 2) return false;
  const double tolerance = 1.5 * peaks[0].bin;  // cycles per pixel
  size_t n = 0;  // the peaks that pair: at least 1 % of the strongest, 48 at most
  while (n < std::min<size_t>(peaks.size(), 48) && peaks[n].power >= 0.01 * peaks[0].power) ++n;
  // The peak nearest f (either sign), or -1.
  auto find = [&](Vec f) {
    for (size_t k = 0; k < n; ++k)
      if (norm(peaks[k].f - f) <= tolerance || norm(peaks[k].f + f) <= tolerance) return int(k);
    return -1;
  };
  // The lenses' pattern multiplies the whole image, so the spectrum repeats
  // at every lattice frequency: each peak (the scene's own, a periodic
  // texture's included) has partners at +-G. A candidate G scores the power
  // of the peaks it pairs; the scene's frequencies pair few.
  auto score = [&](Vec c) {
    double sum = peaks[size_t(std::max(0, find(c)))].power;  // the mean's own copy at G
    for (size_t k = 0; k < n; ++k)
      for (const double sign : {1.0, -1.0}) {
        const int q = find(peaks[k].f + sign * c);
        if (q >= 0) sum += std::sqrt(peaks[k].power * peaks[size_t(q)].power) / 2;
      }
    return sum;
  };
  const size_t candidates = std::min<size_t>(n, 24);
  std::vector<double> scores(candidates);
  for (size_t k = 0; k < candidates; ++k)
    scores[k] = 1 / norm(peaks[k].f) >= kMinPitch ? score(peaks[k].f) : 0.0;
  size_t a = 0;
  for (size_t k = 1; k < candidates; ++k)
    if (scores[k] > scores[a]) a = k;
  if (scores[a] <= 0) return false;
  g1 = peaks[a].f;
  int b = -1;
  for (size_t k = 0; k < candidates; ++k)
    if (scores[k] > 0 && std::fabs(cross(g1, peaks[k].f)) > 0.3 * norm(g1) * norm(peaks[k].f) &&
        (b < 0 || scores[k] > scores[size_t(b)]))
      b = int(k);
  if (b < 0) return false;
  g2 = peaks[size_t(b)].f;
  reduce_basis(g1, g2);
  // A finer reciprocal lattice (a coarser grid) when a half or a third of a
  // lattice vector is as much a repetition of the spectrum: the strongest
  // pairs may be harmonics of a fundamental weaker than they are.
  const double strongest = score(g1);
  for (int round = 0; round < 4; ++round) {
    const Vec finer[] = {0.5 * g1,
                         0.5 * g2,
                         0.5 * (g1 + g2),
                         (1 / 3.0) * g1,
                         (1 / 3.0) * g2,
                         (1 / 3.0) * (g1 + g2),
                         (1 / 3.0) * (g1 - g2)};
    bool changed = false;
    for (const Vec h : finer)
      if (norm(h) >= 1 / kMaxPeriod && find(h) >= 0 &&
          peaks[size_t(find(h))].power >= kMinRelativePower * peaks[0].power &&
          score(h) >= 0.25 * strongest) {
        // The lattice of g1, g2 and h: h replaces the basis vector it divides.
        Vec u = h, v = std::fabs(cross(h, g1)) > std::fabs(cross(h, g2)) ? g1 : g2;
        reduce_basis(u, v);
        g1 = u, g2 = v;
        changed = true;
        break;
      }
    if (!changed) break;
  }
  return true;
}

}  // namespace lf::calibration
