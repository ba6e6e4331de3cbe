#pragma once
// The forward model of shared/spec/synthetic.md, shared by the lenslet
// generator and the all-in-focus ground truth: where a pixel looks in each
// layer, how much of the layer covers it there, and the composite colour.
#include <vector>

#include "lfview/render/hex_raster.hpp"
#include "lfview/synth/synth.hpp"

namespace lf::synth::detail {

// World coordinate of `offset` pixels into cell `cell` at `scale` pixels per
// unit. The lenslet (offset from the patch anchor, scale P) and the ground
// truth (offset inside the output cell, scale S) both go through this one
// expression, so SSP at P reproduces the ground truth at S = P bit for bit.
inline double world(int cell, int offset, double scale) {
  return cell + (offset + 0.5) / scale;
}

// Signed distance from (x, y) to a shape's boundary, negative inside.
double signed_distance(const Shape& shape, double x, double y);

// The layer's coverage in [0, 1] at world point (x, y), where it is sampled
// at `patch` pixels per unit (the width of a soft edge is one such pixel).
double coverage(const Layer& layer, double x, double y, double patch);

// A slanted layer's patch size at world X (at least 1).
double slanted_patch(const Layer& layer, double x, int cols);

// The front-most layer's patch size at the middle of MI (i, j), rounded half
// up for a slanted layer (spec "Ground truth"), and unrounded.
int true_patch(const Scene& scene, int i, int j);
double true_patch_real(const Scene& scene, int i, int j);

// Where MI (i, j) sits in the world, exactly (docs/synthetic-hexagonal.md):
// (j, i) on a rectangular grid; hexagonal rows (j + s(i)/2, i rho), columns
// (j rho', i + t(j)/2), in units of the pitch along the staggered lines.
PointD mi_world(const GridSpec& grid, int i, int j);

class Model {
 public:
  explicit Model(const Scene& scene);
  // The composite colour lenslet pixel (r, c) of MI (i, j) sees: every layer
  // at its own world point (parallax), front to back. (r, c) may be
  // fractional: a turned grid's sensor pixels lie between the MI's own.
  Rgb lenslet(int i, int j, double r, double c) const;
  // The composite at world point (x, y), every layer sampled there.
  Rgb world_point(double x, double y) const;
  // The composite that MI (i, j) shows at output pixel (u, v) of its cell,
  // counted from the cell's top-left pixel, on a hexagonal grid's output
  // raster of cell size S: every layer at the MI's own anchor in that layer
  // plus (u + 0.5, v + 0.5) / S (docs/synthetic-hexagonal.md, ground truth).
  Rgb cell_point(int i, int j, int u, int v, int S) const;

 private:
  // Where lenslet pixel (r, c) of MI (i, j) looks in layer L, and at how many
  // pixels per unit it samples it there.
  void locate(size_t layer, int i, int j, double r, double c, double& x, double& y,
              double& patch) const;
  // The world point of MI (i, j)'s cell at the layer's patch size: its cell's
  // anchor on that layer's output raster (section 3), over the patch size.
  PointD cell_world(size_t layer, int i, int j) const;
  // The layers composited front to back ("over"), each at the world point and
  // patch size where(layer index, x, y, patch) gives for it.
  template <class Where>
  Rgb composite(Where where) const;

  const Scene& scene_;
  std::vector<Texture> textures_;   // effective: seeds mixed with the scene seed
  std::vector<HexRaster> rasters_;  // hexagonal grids: each flat layer's output raster
  int cr_, cc_;
};

// Rgb to the scene's channels: grey is the mean; alpha (2nd of 2, 4th of 4) is 1.
inline void to_channels(const Rgb& rgb, int channels, double* out) {
  if (channels <= 2) {
    out[0] = (rgb[0] + rgb[1] + rgb[2]) / 3.0;
    if (channels == 2) out[1] = 1.0;
    return;
  }
  for (int ch = 0; ch < 3; ++ch) out[ch] = rgb[ch];
  if (channels == 4) out[3] = 1.0;
}

using lf::colour_channels;

}  // namespace lf::synth::detail
