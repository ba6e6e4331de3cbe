#pragma once
// The parts of the robust estimator (docs/robust-estimator.md) that the fast
// path and the reference share: the double formulas applied to exact integer
// sums (sections 2-3), and the aggregation and outputs (sections 4-5), which
// cost O(MIs * D) and are negligible beside the matching.
#include <cstdint>
#include <vector>

#include "lfview/render/disparity.hpp"

namespace lf::detail {

// Section 2: m = (1 - rho) / 2 from the exact cov, va, vc.
double zncc_cost(__int128 cov, __int128 va, __int128 vc);

// Section 3: omega from the reference block's exact va.
double texture_weight(__int128 va, int64_t n, int colour_channels, int64_t maxv);

// Per-neighbour curves of one MI: c_n(d), +infinity where undefined.
struct NeighbourCurves {
  int count = 0;                 // neighbours inside the grid, in order right, left, top, bottom
  std::vector<double> curve[4];  // D + 1 values each
};

// Section 3: the data term C(p, 0..D) of one MI into `out` (D + 1 values).
void data_term(double omega, const NeighbourCurves& curves, int D, double* out);

// Sections 4-5: SGM over the rows x cols grid of data terms (row-major, D + 1
// per MI) and the integer map, sub-pixel map and confidence.
DisparityMap aggregate_robust(int rows, int cols, int D, const std::vector<double>& data,
                              const std::vector<double>& omega);

}  // namespace lf::detail
