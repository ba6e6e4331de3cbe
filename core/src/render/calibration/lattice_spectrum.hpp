#pragma once
// docs/calibrate.md section 2: the lattice's fundamental frequencies from the
// sharp peaks of the signal's 2-D power spectrum.
#include <vector>

#include "render/calibration/grid_signal.hpp"

namespace lf::calibration {

struct SpectralPeak {
  Vec f;                  // cycles per pixel, sub-bin; one of each +-f pair
  double power = 0;       // |F|^2 at the peak's bin
  double prominence = 0;  // power over the median of its surrounding ring
  double bin = 0;         // the spectrum's bin size, cycles per pixel (the larger axis's)
};

// The sharp peaks (prominence >= kMinProminence) of the central crop's
// spectrum with periods from 6 to 400 pixels, strongest first.
std::vector<SpectralPeak> spectral_peaks(const Signal& s);

// The reciprocal lattice's reduced basis from the peaks (section 3's first
// half): false when fewer than two independent peaks stand out.
bool reciprocal_basis(const std::vector<SpectralPeak>& peaks, Vec& g1, Vec& g2);

constexpr double kMinProminence = 12;
// The finest lattice looked for: rows (or lenses) at least this far apart, pixels.
constexpr double kMinPitch = 10;

}  // namespace lf::calibration
