#include "synth/model.hpp"

#include <algorithm>
#include <cmath>

namespace lf::synth::detail {
namespace {

// Exact signed distance to the box [x0, x1] x [y0, y1].
double box_distance(double x, double y, double x0, double y0, double x1, double y1) {
  const double dx = std::max(x0 - x, x - x1), dy = std::max(y0 - y, y - y1);
  return std::hypot(std::max(dx, 0.0), std::max(dy, 0.0)) + std::min(std::max(dx, dy), 0.0);
}

// Head (an ellipse), neck (a box) and shoulders (a box rounded at its top
// corners, open downwards): a portrait's bust. Approximate distances suffice
// for a one-pixel soft edge.
double silhouette_distance(const Shape& s, double x, double y) {
  const double h = s.height;
  const double a = 0.15 * h, b = 0.22 * h;  // head radii
  const double ex = (x - s.cx) / a, ey = (y - (s.top + b)) / b;
  const double head = (std::hypot(ex, ey) - 1.0) * std::min(a, b);
  const double neck =
      box_distance(x, y, s.cx - 0.065 * h, s.top + 0.38 * h, s.cx + 0.065 * h, s.top + 0.62 * h);
  const double half = 0.45 * h, round = 0.22 * h, shoulder_top = s.top + 0.58 * h;
  const double dx = std::fabs(x - s.cx) - (half - round), dy = (shoulder_top + round) - y;
  const double shoulders =
      std::hypot(std::max(dx, 0.0), std::max(dy, 0.0)) + std::min(std::max(dx, dy), 0.0) - round;
  return std::min({head, neck, shoulders});
}

constexpr uint64_t kSeedStride = 0x9e3779b97f4a7c15ull;  // odd: seeds never collide

}  // namespace

double signed_distance(const Shape& s, double x, double y) {
  switch (s.kind) {
    case ShapeKind::Rect:
      return box_distance(x, y, s.x0, s.y0, s.x1, s.y1);
    case ShapeKind::Disc:
      return std::hypot(x - s.cx, y - s.cy) - s.r;
    case ShapeKind::Silhouette:
      return silhouette_distance(s, x, y);
  }
  return 1.0;
}

double coverage(const Layer& L, double x, double y, double patch) {
  if (L.mask.empty()) return L.invert ? 0.0 : 1.0;
  double d = INFINITY;
  for (const Shape& s : L.mask) d = std::min(d, signed_distance(s, x, y));
  const double a =
      L.edge == Edge::Hard ? (d < 0 ? 1.0 : 0.0) : std::clamp(0.5 - d * patch, 0.0, 1.0);
  return L.invert ? 1.0 - a : a;
}

double slanted_patch(const Layer& L, double x, int cols) {
  return std::max(1.0, L.patch_left + (L.patch_right - L.patch_left) * x / cols);
}

PointD mi_world(const GridSpec& g, int i, int j) {
  if (!g.hexagonal()) return {double(j), double(i)};
  if (g.stagger == Stagger::Rows) {
    const int s = (i % 2 != 0) == g.shift_odd ? 1 : 0;
    return {j + s / 2.0, i * g.pitch_y / g.pitch_x};
  }
  const int t = (j % 2 != 0) == g.shift_odd ? 1 : 0;
  return {j * g.pitch_x / g.pitch_y, i + t / 2.0};
}

double true_patch_real(const Scene& scene, int i, int j) {
  const PointD w = mi_world(scene.grid, i, j);
  const double x = w.x + 0.5, y = w.y + 0.5;
  for (size_t k = 0; k < scene.layers.size(); ++k) {
    const Layer& L = scene.layers[k];
    const double p = L.slanted ? slanted_patch(L, x, scene.cols) : L.patch;
    if (k + 1 == scene.layers.size() || coverage(L, x, y, p) >= 0.5) return p;
  }
  return 0;
}

int true_patch(const Scene& scene, int i, int j) {
  return int(std::floor(true_patch_real(scene, i, j) + 0.5));  // a layer's own P is whole
}

Model::Model(const Scene& scene) : scene_(scene) {
  int w = 0, h = 0;
  mi_block_size(scene.grid, w, h);
  cr_ = h / 2;
  cc_ = w / 2;
  const GridSpec& g = scene.grid;
  const bool rows = g.stagger == Stagger::Rows;
  for (const Layer& L : scene.layers) {
    Texture t = L.texture;
    t.seed += (scene.seed - 1) * kSeedStride;
    textures_.push_back(t);
    if (g.hexagonal())
      rasters_.emplace_back(rows ? scene.rows : scene.cols, rows ? scene.cols : scene.rows,
                            rows ? g.pitch_y / g.pitch_x : g.pitch_x / g.pitch_y,
                            g.shift_odd ? 0 : 1, std::max(1, L.slanted ? 1 : L.patch));
  }
}

PointD Model::cell_world(size_t layer, int i, int j) const {
  if (!scene_.grid.hexagonal()) return {double(j), double(i)};
  const HexRaster& r = rasters_[layer];
  const double P = r.cell();
  if (scene_.grid.stagger == Stagger::Rows) return {r.cell_left(i, j) / P, r.cell_top(i) / P};
  return {r.cell_top(j) / P, r.cell_left(j, i) / P};  // the transposed raster
}

void Model::locate(size_t layer, int i, int j, double r, double c, double& x, double& y,
                   double& patch) const {
  const Layer& L = scene_.layers[layer];
  const bool flip = scene_.flip;
  if (!L.slanted) {
    const int P = L.patch;
    const int c0 = cc_ - P / 2, r0 = cr_ - P / 2;
    const PointD a = cell_world(layer, i, j);
    x = a.x + ((flip ? c0 + P - 1 - c : c - c0) + 0.5) / P;
    y = a.y + ((flip ? r0 + P - 1 - r : r - r0) + 0.5) / P;
    patch = P;
    return;
  }
  // X = X0 + 0.5 + t / P(X) with P(X) = a + b X: solve b e^2 + q e - t = 0 for
  // e = X - (X0 + 0.5), q = P(X0 + 0.5), in the cancellation-free form.
  const PointD at = mi_world(scene_.grid, i, j);
  const double t = flip ? cc_ - c : c - cc_, base = at.x + 0.5;
  const double b = (L.patch_right - L.patch_left) / scene_.cols, q = L.patch_left + b * base;
  const double disc = q * q + 4 * b * t;
  const double denom = q + std::sqrt(std::max(disc, 0.0));
  const double e = disc >= 0 && denom > 1e-12 ? 2 * t / denom : -q / (2 * b);
  x = base + e;
  patch = slanted_patch(L, x, scene_.cols);
  y = at.y + 0.5 + (flip ? cr_ - r : r - cr_) / patch;
}

template <class Where>
Rgb Model::composite(Where where) const {
  Rgb colour{0, 0, 0};
  double transmit = 1.0;
  const size_t n = scene_.layers.size();
  for (size_t k = 0; k < n; ++k) {
    const Layer& L = scene_.layers[k];
    double x, y, patch;
    where(k, x, y, patch);
    const double a =
        k + 1 == n ? 1.0 : coverage(L, x, y, patch);  // the back layer covers everything
    if (a <= 0) continue;
    const Rgb t = sample_texture(textures_[k], x, y);
    for (int ch = 0; ch < 3; ++ch) colour[ch] += transmit * a * t[ch];
    transmit *= 1.0 - a;
    if (transmit <= 0) break;
  }
  return colour;
}

Rgb Model::lenslet(int i, int j, double r, double c) const {
  return composite(
      [&](size_t k, double& x, double& y, double& patch) { locate(k, i, j, r, c, x, y, patch); });
}

Rgb Model::world_point(double wx, double wy) const {
  return composite([&](size_t k, double& x, double& y, double& patch) {
    const Layer& L = scene_.layers[k];
    x = wx, y = wy;
    patch = L.slanted ? slanted_patch(L, wx, scene_.cols) : L.patch;
  });
}

Rgb Model::cell_point(int i, int j, int u, int v, int S) const {
  return composite([&](size_t k, double& x, double& y, double& patch) {
    const Layer& L = scene_.layers[k];
    // A flat layer's anchor is its cell on its own raster, as the lenslet's
    // (locate); a slanted layer's the exact MI position.
    const PointD a = L.slanted ? mi_world(scene_.grid, i, j) : cell_world(k, i, j);
    x = a.x + (u + 0.5) / S;
    y = a.y + (v + 0.5) / S;
    patch = L.slanted ? slanted_patch(L, x, scene_.cols) : L.patch;
  });
}

}  // namespace lf::synth::detail
