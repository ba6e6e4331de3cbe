// Where the forward model centres each MI, and a found lattice's distance
// from it (lfview/synth/synth.hpp).
#include <algorithm>
#include <cmath>

#include "lfview/synth/synth.hpp"

namespace lf::synth {

PointD drawn_mi_centre(const LensletGrid& g, int i, int j) {
  const PointD l = g.lattice_point(i, j);
  const double dx = (g.mi_width() - 1) / 2.0, dy = (g.mi_height() - 1) / 2.0;
  if (g.rectilinear()) return {l.x + dx, l.y + dy};
  // Turned or hexagonal cells (generate.cpp, write_cells): the centre pixel
  // (block corner plus (w / 2, h / 2)) sees the MI frame turned about it.
  const double cx = g.center_col(), cy = g.center_row();
  const double t = g.spec().rotation * M_PI / 180, c = std::cos(t), s = std::sin(t);
  const double ox = dx - cx, oy = dy - cy;
  return {l.x + cx + c * ox - s * oy, l.y + cy + s * ox + c * oy};
}

double worst_centre_error(const LensletGrid& truth, const GridSpec& found) {
  const LensletGrid probe(truth.image_width(), truth.image_height(), found);
  // The found lattice's MI centres: its lattice points moved as its MI (0, 0).
  const PointD c00 = probe.mi_centre(0, 0), l00 = probe.lattice_point(0, 0);
  double worst = 0;
  for (int i = 0; i < truth.rows(); ++i)
    for (int j = 0; j < truth.cols(); ++j) {
      const PointD t = drawn_mi_centre(truth, i, j);
      double nearest = 1e300;
      for (int a = -3; a < probe.rows() + 3; ++a)
        for (int b = -3; b < probe.cols() + 3; ++b) {
          const PointD l = lattice_point(found, a, b);
          nearest =
              std::min(nearest, std::hypot(l.x + c00.x - l00.x - t.x, l.y + c00.y - l00.y - t.y));
        }
      worst = std::max(worst, nearest);
    }
  return worst;
}

}  // namespace lf::synth
