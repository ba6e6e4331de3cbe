// lfview calibrate: docs/calibrate.md, sections 1 to 6 in order.
#include "lfview/render/find_grid.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <vector>

#include "lfview/render/algorithms.hpp"
#include "lfview/render/hex_raster.hpp"
#include "lfview/render/lattice.hpp"
#include "lfview/render/mi_stack.hpp"
#include "lfview/util/error.hpp"
#include "lfview/util/format.hpp"
#include "render/calibration/grid_signal.hpp"
#include "render/calibration/lattice_refine.hpp"
#include "render/calibration/lattice_spectrum.hpp"

namespace lf {
namespace {

using calibration::Vec;

// Above this RMS (pixels) of the MIs' centres about the lattice, the centres
// are measured again over windows of kWideWindow pitches.
constexpr double kMaxMiResidual = 1.0, kWideWindow = 6;

// Section 3: the layout, stagger, pitches and rotation of a reduced basis.
Lattice lattice_of(Vec e1, Vec e2) {
  using calibration::cross;
  using calibration::dot;
  using calibration::norm;
  Lattice l;
  if (dot(e1, e2) < 0) e2 = -1.0 * e2;
  const double area = std::fabs(cross(e1, e2));
  const double cosine = dot(e1, e2) / (norm(e1) * norm(e2));
  auto axis_angle = [](Vec v, bool x_axis) {  // degrees from the nearer direction of an axis
    const double a = std::atan2(x_axis ? v.y : v.x, x_axis ? v.x : v.y) * 180 / std::numbers::pi;
    return std::fabs(std::remainder(a, 180.0));
  };
  if (cosine < 0.25) {
    // Rectangular: the basis vector nearer the x axis runs along the rows.
    if (axis_angle(e2, true) < axis_angle(e1, true)) std::swap(e1, e2);
    if (e1.x < 0) e1 = -1.0 * e1;
    l.layout = GridLayout::Rectangular;
    l.pitch_x = norm(e1), l.pitch_y = area / norm(e1);
    l.rotation = std::atan2(e1.y, e1.x) * 180 / std::numbers::pi;
    return l;
  }
  // Hexagonal: of the three shortest vectors e1, e2, e2 - e1, the staggered
  // lines run along the one whose two partners are equally long; on a regular
  // lattice (all three alike) along the one nearest an axis.
  const Vec v[3] = {e1, e2, e2 - e1};
  int along = 0;
  double shortest = 1e300, longest = 0;
  for (const Vec u : v)
    shortest = std::min(shortest, norm(u)), longest = std::max(longest, norm(u));
  if (longest < 1.03 * shortest) {
    double best = 1e300;
    for (int k = 0; k < 3; ++k)
      for (const bool x_axis : {true, false})
        if (axis_angle(v[k], x_axis) < best) best = axis_angle(v[k], x_axis), along = k;
  } else {
    double best = 1e300;
    for (int k = 0; k < 3; ++k) {
      const double mismatch = std::fabs(norm(v[(k + 1) % 3]) - norm(v[(k + 2) % 3]));
      if (mismatch < best) best = mismatch, along = k;
    }
  }
  Vec a = v[along];
  const bool rows = axis_angle(a, true) <= axis_angle(a, false);
  if (rows ? a.x < 0 : a.y < 0) a = -1.0 * a;
  l.layout = GridLayout::Hexagonal;
  l.stagger = rows ? Stagger::Rows : Stagger::Columns;
  if (rows) {
    l.pitch_x = norm(a), l.pitch_y = area / norm(a);
    l.rotation = std::atan2(a.y, a.x) * 180 / std::numbers::pi;
  } else {
    l.pitch_y = norm(a), l.pitch_x = area / norm(a);
    l.rotation = std::atan2(-a.x, a.y) * 180 / std::numbers::pi;
  }
  return l;
}

}  // namespace

double seam_ratio(const ImageF& im, const LensletGrid& g, int P) {
  // The cell of each output pixel: x / P on rectangular grids, the owner on
  // hexagonal ones (transposed for staggered columns).
  const bool hex = g.hexagonal(), tr = stack_transposed(g);
  const HexRaster R = hex ? HexRaster::of(g, P) : HexRaster(1, 1, 1, 0, P);
  auto cell = [&](int x, int y) -> long {
    if (!hex) return long(y / P) * 65536 + x / P;
    const auto [i, j] = tr ? R.owner(y, x) : R.owner(x, y);
    return long(i) * 65536 + j;
  };
  double border = 0, inside = 0;
  long nb = 0, ni = 0;
  const int C = std::min(3, im.channels);
  auto step = [&](int x0, int y0, int x1, int y1) {
    double d = 0;
    for (int c = 0; c < C; ++c) d += std::fabs(im.at(x1, y1, c) - im.at(x0, y0, c));
    (cell(x0, y0) != cell(x1, y1) ? (++nb, border) : (++ni, inside)) += d;
  };
  for (int y = 0; y < im.height; ++y)
    for (int x = 0; x + 1 < im.width; ++x) step(x, y, x + 1, y);
  for (int y = 0; y + 1 < im.height; ++y)
    for (int x = 0; x < im.width; ++x) step(x, y, x, y + 1);
  return nb && ni && inside > 0 ? (border / nb) / (inside / ni) : 1.0;
}

GridFinding find_grid(const Image& image, const Image* white, const std::string& source) {
  const calibration::Signal s = calibration::signal_of(white ? *white : image);
  const std::string none = source +
                           ": no periodic structure: not a lenslet image, or a flat one "
                           "(calibrate needs the gaps or rims between micro images)";
  if (s.w < 16 || s.h < 16) throw InputError(source + ": too small to find a grid in");
  // Section 2: the fundamentals from the spectrum's sharp peaks.
  Vec g1, g2;
  if (!calibration::reciprocal_basis(calibration::spectral_peaks(s), g1, g2))
    throw InputError(none);
  Vec e1, e2;
  calibration::dual_basis(g1, g2, e1, e2);
  calibration::reduce_basis(e1, e2);
  // Section 4: the lattice's mean frequencies, then every MI's centre.
  calibration::dual_basis(e1, e2, g1, g2);
  g1 = calibration::refine_frequency(s, g1);
  g2 = calibration::refine_frequency(s, g2);
  calibration::dual_basis(g1, g2, e1, e2);
  calibration::LatticeFit fit;
  const Vec c_mean = calibration::lattice_offset(s, g1, g2);
  if (!calibration::refine_lattice(s, c_mean, e1, e2, 3, fit) || fit.similarity < 0.05)
    throw InputError(none);
  // A textured scene moves the MIs' centres by pixels: wider windows then.
  if (fit.residual > kMaxMiResidual) {
    calibration::LatticeFit wide;
    if (calibration::refine_lattice(s, c_mean, e1, e2, kWideWindow, wide)) fit = wide;
  }
  e1 = fit.e1, e2 = fit.e2;
  calibration::reduce_basis(e1, e2);
  // The lattice point nearest the image's centre.
  calibration::dual_basis(e1, e2, g1, g2);
  const Vec mid = Vec{s.w / 2.0, s.h / 2.0} - fit.c0;
  fit.c0 = fit.c0 + std::round(calibration::dot(g1, mid)) * e1 +
           std::round(calibration::dot(g2, mid)) * e2;
  GridFinding out;
  out.residual = fit.residual;
  out.kept = fit.kept;
  out.measured = fit.measured;
  out.confidence = std::min(1.0, 2 * fit.similarity) * fit.kept / std::max(1, fit.measured);
  // Section 5: the camera, its rotation 0 where that moves no MI centre by
  // more than a tenth of a pixel.
  Lattice l = lattice_of(e1, e2);
  const double reach =
      std::hypot(std::max(fit.c0.x, s.w - fit.c0.x), std::max(fit.c0.y, s.h - fit.c0.y));
  if (std::fabs(l.rotation) * std::numbers::pi / 180 * reach < 0.1) l.rotation = 0;
  l.centre = {fit.c0.x, fit.c0.y};
  l.flip = false;
  out.camera = lattice_camera(l, image.width(), image.height(), source);
  // Section 6: flip by the seams of SSP both ways.
  LightField lf;
  lf.image = image;
  lf.grid = LensletGrid(image.width(), image.height(), out.camera.grid);
  attach_mi_stack(lf);
  const int P = std::max(3, floor_to_odd(std::min(lf.grid.mi_width(), lf.grid.mi_height()) / 5.0));
  RenderSettings rs;
  rs.algorithm = Algorithm::SSP;
  rs.patch = P;
  lf.flip = false;
  out.seam_plain = seam_ratio(render(lf, rs), lf.grid, P);
  lf.flip = true;
  out.seam_flipped = seam_ratio(render(lf, rs), lf.grid, P);
  out.camera.flip = out.seam_flipped < out.seam_plain;
  const double hi = std::max(out.seam_plain, out.seam_flipped),
               lo = std::max(1e-9, std::min(out.seam_plain, out.seam_flipped));
  out.confidence *= std::min(1.0, (hi / lo - 1) * 2);
  return out;
}

}  // namespace lf
