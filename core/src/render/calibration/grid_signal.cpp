// The grid finder's signal and lattice arithmetic (grid_signal.hpp).
#include "render/calibration/grid_signal.hpp"

#include <tbb/parallel_for.h>

#include <algorithm>
#include <utility>

namespace lf::calibration {

double Signal::sample(double x, double y) const {
  const double fx = std::floor(x), fy = std::floor(y);
  const int x0 = int(fx), y0 = int(fy);
  const double ax = x - fx, ay = y - fy;
  auto px = [&](int xi, int yi) -> double {
    return xi < 0 || yi < 0 || xi >= w || yi >= h ? 0.0 : at(xi, yi);
  };
  return (1 - ay) * ((1 - ax) * px(x0, y0) + ax * px(x0 + 1, y0)) +
         ay * ((1 - ax) * px(x0, y0 + 1) + ax * px(x0 + 1, y0 + 1));
}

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

void dual_basis(Vec e1, Vec e2, Vec& g1, Vec& g2) {
  const double det = cross(e1, e2);
  g1 = {e2.y / det, -e2.x / det};
  g2 = {-e1.y / det, e1.x / det};
}

void reduce_basis(Vec& b1, Vec& b2) {
  for (int round = 0; round < 64; ++round) {
    if (norm(b2) < norm(b1)) std::swap(b1, b2);
    const double t = std::round(dot(b1, b2) / dot(b1, b1));
    if (t == 0) break;
    b2 = b2 - t * b1;
  }
  if (norm(b2) < norm(b1)) std::swap(b1, b2);
}

}  // namespace lf::calibration
