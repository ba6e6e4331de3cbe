// From a lattice (one MI centre, pitches, angle) to lfview's camera: the
// rotation folded into -45..45 and the index origin chosen
// (lfview/render/lattice.hpp).
#include "lfview/render/lattice.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <queue>
#include <vector>

#include "lfview/util/error.hpp"

namespace lf {
namespace {

constexpr size_t kCandidates = 12;  // for MI (0, 0), nearest the image's top-left corner
constexpr long kReach = 8;          // lines (and pitches along them) searched for them

bool is_rows(const Lattice& l) {
  return l.layout == GridLayout::Rectangular || l.stagger == Stagger::Rows;
}

// Lattice coordinates: `n` counts the lines across (rows when rows are
// staggered), `h` the position along them, in half pitches on a hexagonal
// lattice (h and n of the same parity) and whole pitches on a rectangular one.
struct Node {
  long n = 0, h = 0;
};

// The unrotated offset of node (n, h) from the lattice's centre.
PointD node_offset(const Lattice& l, Node q) {
  const bool hex = l.layout == GridLayout::Hexagonal;
  const double along = hex ? q.h / 2.0 : double(q.h);
  return is_rows(l) ? PointD{along * l.pitch_x, q.n * l.pitch_y}
                    : PointD{q.n * l.pitch_x, along * l.pitch_y};
}

PointD turn(double degrees, PointD v) {
  if (degrees == 0) return v;
  const double t = degrees * std::numbers::pi / 180, c = std::cos(t), s = std::sin(t);
  return {c * v.x - s * v.y, s * v.x + c * v.y};
}

PointD node_centre(const Lattice& l, Node q) {
  const PointD o = turn(l.rotation, node_offset(l, q));
  return {l.centre.x + o.x, l.centre.y + o.y};
}

// The nearest node to image point p.
Node nearest_node(const Lattice& l, PointD p) {
  const PointD v = turn(-l.rotation, {p.x - l.centre.x, p.y - l.centre.y});
  const double along = is_rows(l) ? v.x / l.pitch_x : v.y / l.pitch_y;
  const double across = is_rows(l) ? v.y / l.pitch_y : v.x / l.pitch_x;
  Node q{std::lround(across), 0};
  if (l.layout == GridLayout::Hexagonal) {
    // h of n's parity nearest 2 * along.
    long h = std::lround(2 * along);
    if ((h - q.n) % 2 != 0) h += (2 * along > h) ? 1 : -1;
    q.h = h;
  } else {
    q.h = std::lround(along);
  }
  return q;
}

// The pattern step of node q (section 8): along the line 1 per pitch, one
// line across and half a pitch along advances it by 2 (half a pitch back: 1).
int pattern_step(const Lattice& l, Node q) {
  const long k = l.layout == GridLayout::Hexagonal ? (q.h + 3 * q.n) / 2 : q.h + q.n;
  return int(((k % 3) + 3) % 3);
}

int type_at(const Lattice& l, PointD p) {
  return l.lens_types == 3 ? l.types_from_centre[pattern_step(l, nearest_node(l, p))] : 0;
}

double fold_angle(double a) {
  a = std::fmod(a, 360.0);
  if (a > 180) a -= 360;
  if (a <= -180) a += 360;
  return a;
}

}  // namespace

Lattice fold_rotation(Lattice l) {
  const Lattice source = l;
  const bool hex = l.layout == GridLayout::Hexagonal;
  const double theta = fold_angle(l.rotation);
  // A regular hexagonal lattice is also symmetric under turns of 60 degrees.
  const bool regular =
      hex && std::fabs((is_rows(l) ? l.pitch_y / l.pitch_x : l.pitch_x / l.pitch_y) -
                       std::sqrt(3.0) / 2) < 1e-6;
  // Turns that map the lattice onto itself or onto the other stagger (odd k):
  // 30 degrees for a regular hexagonal lattice, 90 for any other.
  const double step = regular ? 30.0 : 90.0;
  double best = theta;
  bool swap = false;
  for (int k = -12; k <= 12; ++k) {
    const double a = fold_angle(theta - step * k);
    if (std::fabs(a) < std::fabs(best) - 1e-12) {
      best = a;
      swap = k % 2 != 0;
    }
  }
  l.rotation = best;
  if (swap) {
    std::swap(l.pitch_x, l.pitch_y);
    if (hex) l.stagger = l.stagger == Stagger::Rows ? Stagger::Columns : Stagger::Rows;
  }
  // The lens types follow the points, not the labels.
  for (int k = 0; k < 3; ++k)
    l.types_from_centre[k] = type_at(source, node_centre(l, Node{0, hex ? 2 * k : k}));
  return l;
}

Lattice camera_lattice(const LensletGrid& g, bool flip) {
  const GridSpec& s = g.spec();
  Lattice l;
  l.layout = s.layout;
  l.stagger = s.stagger;
  l.pitch_x = s.pitch_x;
  l.pitch_y = s.pitch_y;
  l.rotation = s.rotation;
  l.centre = g.mi_centre(0, 0);
  l.flip = flip;
  l.lens_types = s.lens_types;
  for (int k = 0; k < 3; ++k) {
    const bool rows = !s.hexagonal() || s.stagger == Stagger::Rows;
    l.types_from_centre[pattern_step(l, nearest_node(l, g.mi_centre(rows ? 0 : k, rows ? k : 0)))] =
        g.lens_type(rows ? 0 : k, rows ? k : 0);
  }
  return l;
}

Camera lattice_camera(const Lattice& input, int W, int H, const std::string& source) {
  const Lattice l = fold_rotation(input);
  const bool hex = l.layout == GridLayout::Hexagonal, rows = is_rows(l);
  const double d = rows ? l.pitch_x : l.pitch_y;  // hexagonal: the lens diameter
  const double ex = hex ? d : l.pitch_x, ey = hex ? d : l.pitch_y;
  const int w = int(std::floor(hex ? d : l.pitch_x)), h = int(std::floor(hex ? d : l.pitch_y));
  auto block_fits = [&](PointD c) {
    const double x = std::floor(c.x - (ex - 1) / 2 + 0.5), y = std::floor(c.y - (ey - 1) / 2 + 0.5);
    return x >= 0 && y >= 0 && x + w <= W && y + h <= H;
  };
  // Candidates for MI (0, 0): the fitting nodes nearest the image's top-left
  // corner (the grid is the largest rectangle of indices from there), looked
  // for within kReach lines of the node nearest that corner; each candidate is
  // counted by resolving its whole grid, so few (a camera file of millions of
  // MIs must not take minutes).
  const Node corner = nearest_node(l, PointD{0, 0});
  using Scored = std::pair<double, std::pair<long, long>>;
  std::priority_queue<Scored> nearest;  // the kCandidates nearest, farthest on top
  for (long n = corner.n - kReach; n <= corner.n + kReach; ++n)
    for (long k = corner.h - 2 * kReach; k <= corner.h + 2 * kReach; ++k) {
      if (hex && (k - n) % 2 != 0) continue;
      const PointD c = node_centre(l, Node{n, k});
      if (!block_fits(c)) continue;
      nearest.push({std::hypot(c.x, c.y), {n, k}});
      if (nearest.size() > kCandidates) nearest.pop();
    }
  std::vector<Scored> order;
  for (; !nearest.empty(); nearest.pop()) order.push_back(nearest.top());
  std::reverse(order.begin(), order.end());
  Camera best;
  long best_count = 0;
  for (const Scored& cand : order)
    for (const bool shift_odd : {true, false}) {
      if (!hex && !shift_odd) continue;
      const Node q0{cand.second.first, cand.second.second};
      GridSpec s;
      s.layout = l.layout;
      s.stagger = l.stagger;
      s.shift_odd = shift_odd;
      s.pitch_x = l.pitch_x;
      s.pitch_y = l.pitch_y;
      s.rotation = l.rotation;
      // MI (0, 0) is shifted by half a pitch when even lines are the shifted ones.
      const double half = hex && !shift_odd ? 0.5 : 0.0;
      const PointD back =
          turn(l.rotation, rows ? PointD{half * l.pitch_x, 0} : PointD{0, half * l.pitch_y});
      const PointD c0 = node_centre(l, q0);
      s.origin_x = c0.x - (ex - 1) / 2 - back.x;
      s.origin_y = c0.y - (ey - 1) / 2 - back.y;
      // The spec's grid wants an origin >= 0; one within half a pixel below 0
      // puts MI (0, 0) on pixel 0 either way.
      if (s.rectilinear()) {
        if (s.origin_x > -0.5 && s.origin_x < 0) s.origin_x = 0;
        if (s.origin_y > -0.5 && s.origin_y < 0) s.origin_y = 0;
      }
      s.lens_types = l.lens_types;
      for (int k = 0; k < 3; ++k)
        s.first_types[k] =
            l.lens_types == 3
                ? l.types_from_centre[pattern_step(l, Node{q0.n, q0.h + (hex ? 2 * k : k)})]
                : k;
      try {
        const LensletGrid g(W, H, s);
        const long count = long(g.rows()) * g.cols();
        if (count > best_count) {
          best_count = count;
          best = Camera{s, l.flip};
        }
      } catch (const InputError&) {
        // this MI (0, 0) leaves too little of the image: not a candidate
      }
    }
  if (best_count == 0)
    throw InputError(source + ": no whole micro image of this lattice fits in the " +
                     std::to_string(W) + "x" + std::to_string(H) + " image");
  return best;
}

}  // namespace lf
