#pragma once
// docs/calibrate.md section 4: the lattice's offset from the phases of its
// fundamentals, then every MI's centre measured against the mean MI and the
// lattice fitted to them by robust least squares.
#include <complex>

#include "render/calibration/grid_signal.hpp"

namespace lf::calibration {

struct LatticeFit {
  Vec c0, e1, e2;         // one MI centre (pixel-centre coordinates) and the basis, pixels
  double residual = 0;    // RMS distance of the kept MI centres from the lattice, pixels
  double similarity = 0;  // median correlation of the measured MIs with the mean MI
  int measured = 0, kept = 0;
};

// Over the T x T window with top-left pixel (x0, y0), inside the signal:
// with v = hann(x) hann(y) (s - m), m the window-weighted mean of s,
// energy = sum v^2 and z[i] = sum v exp(-2 pi i g_i . (x0 + x, y0 + y)).
struct WindowSums {
  double energy = 0;
  std::complex<double> z[2];
};
WindowSums window_sums(const Signal& s, Vec g1, Vec g2, int x0, int y0, int T);

// The frequency near g (a spectral peak) where the windowed signal's Fourier
// sum over the whole image is largest (Newton's method on |Z(g)|^2): the
// lattice's mean frequency, to which every micro image adds coherently and
// the scene does not.
Vec refine_frequency(const Signal& s, Vec g);

// A lattice point from the phases of the signal at g1, g2 (the dual basis
// of e1, e2): where the fundamentals peak, on the lenses.
Vec lattice_offset(const Signal& s, Vec g1, Vec g2);

// Refines the lattice (c0, e1, e2), good to a few pixels over the image, to
// the MI centres, each measured over a window of `window_pitches` pitches; false when fewer than 6
// MIs agree with the mean MI.
bool refine_lattice(const Signal& s, Vec c0, Vec e1, Vec e2, double window_pitches,
                    LatticeFit& out);

}  // namespace lf::calibration
