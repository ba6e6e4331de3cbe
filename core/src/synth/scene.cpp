// Scene validation and size: every bad field is one InputError naming it.
#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "lfview/util/error.hpp"
#include "lfview/util/format.hpp"
#include "synth/model.hpp"

namespace lf::synth {
namespace {

[[noreturn]] void bad(const std::string& field, double value, const std::string& valid) {
  throw InputError("scene " + field + " " + fmt_num(value) + ": " + valid);
}

void check_range(const std::string& field, double v, double lo, double hi,
                 const std::string& valid) {
  if (!std::isfinite(v) || v < lo || v > hi) bad(field, v, valid);
}

}  // namespace

namespace {

// The extent of the generated MIs' blocks (rectilinear grids: the spec's
// last MI ends the image; others: the blocks' bounding box).
void grid_extent(const Scene& s, int& width, int& height, int& min_x, int& min_y) {
  int w = 0, h = 0;
  mi_block_size(s.grid, w, h);
  if (s.grid.rectilinear()) {
    width = int(std::floor(s.grid.origin_x + (s.cols - 1) * s.grid.pitch_x + 0.5)) + w;
    height = int(std::floor(s.grid.origin_y + (s.rows - 1) * s.grid.pitch_y + 0.5)) + h;
    min_x = min_y = 0;
    return;
  }
  width = height = 0;
  min_x = min_y = std::numeric_limits<int>::max();
  // The extremes of an affine lattice lie on the grid's border rows and columns.
  auto take = [&](int i, int j) {
    const PointD l = lattice_point(s.grid, i, j);
    const int x = int(std::floor(l.x + 0.5)), y = int(std::floor(l.y + 0.5));
    width = std::max(width, x + w), height = std::max(height, y + h);
    min_x = std::min(min_x, x), min_y = std::min(min_y, y);
  };
  for (int i = 0; i < s.rows; ++i)
    for (int j : {0, 1, s.cols - 2, s.cols - 1})
      if (j >= 0 && j < s.cols) take(i, j);
  for (int j = 0; j < s.cols; ++j)
    for (int i : {0, 1, s.rows - 2, s.rows - 1})
      if (i >= 0 && i < s.rows) take(i, j);
}

}  // namespace

int image_width(const Scene& s) {
  int w, h, x, y;
  grid_extent(s, w, h, x, y);
  return w;
}

int image_height(const Scene& s) {
  int w, h, x, y;
  grid_extent(s, w, h, x, y);
  return h;
}

void validate(const Scene& s) {
  check_range("mi (pitch x)", s.grid.pitch_x, 1, 4096,
              "the micro-image pitch must be 1..4096 pixels");
  check_range("mi (pitch y)", s.grid.pitch_y, 1, 4096,
              "the micro-image pitch must be 1..4096 pixels");
  const double lowest = s.grid.rectilinear() ? 0 : -1e5;
  check_range("offset x", s.grid.origin_x, lowest, 1e5, "the grid origin must be >= 0");
  check_range("offset y", s.grid.origin_y, lowest, 1e5, "the grid origin must be >= 0");
  check_range("grid rows", s.rows, 1, kMaxGridSide, "the grid needs at least one micro-image row");
  check_range("grid cols", s.cols, 1, kMaxGridSide,
              "the grid needs at least one micro-image column");
  check_range("rotation", s.grid.rotation, -45, 45, "the grid rotation must be -45..45 degrees");
  if (s.grid.lens_types != 1 && s.grid.lens_types != 3)
    bad("lens_types", s.grid.lens_types, "valid: 1 or 3 lens types");
  if (!s.grid.rectilinear()) {
    int w, h, x, y;
    grid_extent(s, w, h, x, y);
    if (x < 0 || y < 0)
      throw InputError("scene offset " + fmt_num(s.grid.origin_x) + "," + fmt_num(s.grid.origin_y) +
                       ": the turned or staggered grid leaves the "
                       "image by " +
                       std::to_string(std::max(-x, -y)) + " pixels at the " +
                       (x < 0 ? "left" : "top") + "; move the origin by that");
  }
  const double pixels = double(image_width(s)) * image_height(s);
  if (pixels > double(1u << 28))
    throw InputError("scene size " + std::to_string(image_width(s)) + "x" +
                     std::to_string(image_height(s)) +
                     ": more than 2^28 pixels; use a smaller grid or MI size");
  if (s.channels < 1 || s.channels > 4) bad("channels", s.channels, "valid: 1, 2, 3 or 4");
  if (s.bits != 8 && s.bits != 16) bad("bits", s.bits, "valid: 8 or 16");
  check_range("noise", s.noise, 0, kMaxNoise,
              "the noise standard deviation (8-bit steps) must be >= 0");
  check_range("vignetting", s.vignetting, 0, kMaxVignetting,
              "the vignetting strength must be 0..1");
  for (const auto& [i, j] : s.dead)
    if (i < 0 || i >= s.rows || j < 0 || j >= s.cols)
      throw InputError("scene dead micro image (" + std::to_string(i) + ", " + std::to_string(j) +
                       "): outside the " + std::to_string(s.rows) + "x" + std::to_string(s.cols) +
                       " grid");
  if (s.layers.empty())
    throw InputError("scene layers: a scene needs at least one layer (the back one)");
  for (size_t k = 0; k < s.layers.size(); ++k) {
    const Layer& L = s.layers[k];
    const std::string name = "layers[" + std::to_string(k) + "]";
    if (L.slanted) {
      check_range(name + ".patch_left", L.patch_left, 1, 4096,
                  "a slanted layer's patch sizes must be 1..4096");
      check_range(name + ".patch_right", L.patch_right, 1, 4096,
                  "a slanted layer's patch sizes must be 1..4096");
    } else if (L.patch < 1 || L.patch > 4096) {
      bad(name + ".patch", L.patch,
          "a patch size is an integer 1..4096 (pixels per micro-image pitch)");
    }
    check_range(name + ".texture.max_frequency", L.texture.max_frequency, 0, 1e4,
                "the band limit must be >= 0 cycles per micro image");
    for (int ch = 0; ch < 3; ++ch)
      check_range(name + ".texture.tint", L.texture.tint[ch], 0, 1e3, "tints must be >= 0");
    if (k + 1 == s.layers.size() && (!L.mask.empty() || L.invert))
      throw InputError("scene " + name + ": the back layer covers everything; remove its mask");
    for (size_t m = 0; m < L.mask.size(); ++m) {
      const Shape& sh = L.mask[m];
      const std::string sn = name + ".mask[" + std::to_string(m) + "]";
      const double values[] = {sh.x0, sh.y0, sh.x1, sh.y1, sh.cx, sh.cy, sh.r, sh.top, sh.height};
      for (double v : values)
        if (!std::isfinite(v)) bad(sn, v, "shape coordinates must be finite");
      if (sh.kind == ShapeKind::Disc && sh.r <= 0)
        bad(sn + ".r", sh.r, "a disc's radius must be > 0");
      if (sh.kind == ShapeKind::Silhouette && sh.height <= 0)
        bad(sn + ".height", sh.height, "a silhouette's height must be > 0");
      if (sh.kind == ShapeKind::Rect && (sh.x1 <= sh.x0 || sh.y1 <= sh.y0))
        throw InputError("scene " + sn + ": a rectangle needs x0 < x1 and y0 < y1");
    }
  }
}

int max_patch(const Scene& s) {
  int m = 1;
  for (const Layer& L : s.layers)
    m = std::max(
        m, L.slanted ? int(std::floor(std::max(L.patch_left, L.patch_right) + 0.5)) : L.patch);
  return m;
}

}  // namespace lf::synth
