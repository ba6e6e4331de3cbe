#pragma once
// What the grid finder works on (docs/calibrate.md): the signal s(x, y) of
// section 1 and 2-vectors in pixels (direct lattice) or cycles per pixel
// (reciprocal lattice).
#include <cmath>
#include <vector>

#include "lfview/image/image.hpp"

namespace lf::calibration {

struct Signal {
  int w = 0, h = 0;
  std::vector<float> v;
  float at(int x, int y) const { return v[size_t(y) * w + x]; }
  // Bilinear at (x, y), pixel-centre coordinates; 0 outside the image.
  double sample(double x, double y) const;
};

// Section 1: the mean of the colour channels (alpha excluded), in 0..1.
Signal signal_of(const Image& image);

// The Hann window's weight at sample k of n (pixel centres k + 1/2): the
// windows of the spectrum and of the phase sums, which leak no energy from a
// crop's borders.
inline double hann(int k, int n) {
  return 0.5 - 0.5 * std::cos(2 * 3.14159265358979323846 * (k + 0.5) / n);
}

struct Vec {
  double x = 0, y = 0;
};
inline Vec operator+(Vec a, Vec b) {
  return {a.x + b.x, a.y + b.y};
}
inline Vec operator-(Vec a, Vec b) {
  return {a.x - b.x, a.y - b.y};
}
inline Vec operator*(double k, Vec a) {
  return {k * a.x, k * a.y};
}
inline double dot(Vec a, Vec b) {
  return a.x * b.x + a.y * b.y;
}
inline double cross(Vec a, Vec b) {
  return a.x * b.y - a.y * b.x;
}
inline double norm(Vec a) {
  return std::hypot(a.x, a.y);
}

// The dual basis: Gi . Ej = 1 when i == j, else 0 (direct <-> reciprocal).
void dual_basis(Vec e1, Vec e2, Vec& g1, Vec& g2);
// Gauss's reduction: the shortest basis of the lattice b1, b2 span, with
// |b1| <= |b2| and |b1 . b2| <= |b1|^2 / 2.
void reduce_basis(Vec& b1, Vec& b2);

}  // namespace lf::calibration
