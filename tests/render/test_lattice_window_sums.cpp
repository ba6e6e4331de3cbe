// calibrate's local phases (docs/calibrate.md section 4): the separable
// Fourier sums of a window against the literal double sum over its pixels.
#include <doctest/doctest.h>

#include <cmath>
#include <complex>
#include <numbers>
#include <random>

#include "render/calibration/lattice_refine.hpp"

namespace {

// The definition, pixel by pixel: one complex exponential per pixel and frequency.
lf::calibration::WindowSums literal_sums(const lf::calibration::Signal& s, lf::calibration::Vec g1,
                                         lf::calibration::Vec g2, int x0, int y0, int T) {
  double mean = 0, wsum = 0;
  for (int y = 0; y < T; ++y)
    for (int x = 0; x < T; ++x) {
      const double w = lf::calibration::hann(x, T) * lf::calibration::hann(y, T);
      mean += w * s.at(x0 + x, y0 + y), wsum += w;
    }
  mean /= wsum;
  lf::calibration::WindowSums out;
  const lf::calibration::Vec g[2] = {g1, g2};
  for (int y = 0; y < T; ++y)
    for (int x = 0; x < T; ++x) {
      const double v =
          lf::calibration::hann(x, T) * lf::calibration::hann(y, T) * (s.at(x0 + x, y0 + y) - mean);
      out.energy += v * v;
      for (int i = 0; i < 2; ++i)
        out.z[i] +=
            v * std::polar(1.0, -2 * std::numbers::pi * (g[i].x * (x0 + x) + g[i].y * (y0 + y)));
    }
  return out;
}

}  // namespace

TEST_CASE("calibrate: a window's separable Fourier sums equal the pixel-by-pixel sums") {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> unit(0, 1);
  lf::calibration::Signal s;
  s.w = 301, s.h = 257;
  s.v.resize(size_t(s.w) * s.h);
  for (float& v : s.v) v = float(unit(rng));
  for (int trial = 0; trial < 40; ++trial) {
    const int T = 8 + int(unit(rng) * 120);
    const int x0 = int(unit(rng) * (s.w - T)), y0 = int(unit(rng) * (s.h - T));
    const lf::calibration::Vec g1{unit(rng) * 0.2 - 0.1, unit(rng) * 0.2 - 0.1},
        g2{unit(rng) * 0.2 - 0.1, unit(rng) * 0.2 - 0.1};
    CAPTURE(trial);
    CAPTURE(T);
    const lf::calibration::WindowSums fast = lf::calibration::window_sums(s, g1, g2, x0, y0, T);
    const lf::calibration::WindowSums ref = literal_sums(s, g1, g2, x0, y0, T);
    CHECK(fast.energy == doctest::Approx(ref.energy).epsilon(1e-12));
    // Relative to the sums' scale, sqrt(energy) T: rounding only.
    const double scale = std::sqrt(ref.energy) * T;
    for (int i = 0; i < 2; ++i) CHECK(std::abs(fast.z[i] - ref.z[i]) < 1e-12 * scale);
  }
}
