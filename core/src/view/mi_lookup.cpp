#include "lfview/view/mi_lookup.hpp"

#include <cmath>

namespace lf {
namespace {

// Index k with start(k) <= p < start(k) + size, among 0..count-1; -1 if none.
// The nearest-integer placement puts k within one of floor((p - origin) / pitch).
template <class Start>
int find_block(double origin, double pitch, int size, int count, int p, Start start) {
  const int guess = int(std::floor((p - origin) / pitch));
  for (int k = guess - 1; k <= guess + 1; ++k)
    if (k >= 0 && k < count && start(k) <= p && p < start(k) + size) return k;
  return -1;
}

}  // namespace

std::optional<MiHit> locate_mi(const LensletGrid& g, int x, int y) {
  const GridSpec& s = g.spec();
  const int j = find_block(s.origin_x, s.pitch_x, g.mi_width(), g.cols(), x,
                           [&](int k) { return g.mi_left(k); });
  const int i = find_block(s.origin_y, s.pitch_y, g.mi_height(), g.rows(), y,
                           [&](int k) { return g.mi_top(k); });
  if (i < 0 || j < 0) return std::nullopt;
  return MiHit{i, j, y - g.mi_top(i), x - g.mi_left(j)};
}

std::optional<MiHit> locate_cell(const LensletGrid& g, int cell, int x, int y) {
  if (cell < 1 || x < 0 || y < 0) return std::nullopt;
  const int i = y / cell, j = x / cell;
  if (i >= g.rows() || j >= g.cols()) return std::nullopt;
  return MiHit{i, j, y % cell, x % cell};
}

}  // namespace lf
