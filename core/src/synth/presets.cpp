// Built-in scenes. Patch sizes are fractions of the MI size, chosen so that a
// layer's disparity stays within what the estimator's default block can find
// (about 5/16 of the MI: 11 of 37, 23 of 74); the demo keeps its own.
#include <algorithm>
#include <cmath>

#include "lfview/synth/synth.hpp"
#include "lfview/util/error.hpp"
#include "lfview/util/format.hpp"

namespace lf::synth {
namespace {

Shape rect(double x0, double y0, double x1, double y1) {
  Shape s;
  s.kind = ShapeKind::Rect;
  s.x0 = x0, s.y0 = y0, s.x1 = x1, s.y1 = y1;
  return s;
}

Shape disc(double cx, double cy, double r) {
  Shape s;
  s.kind = ShapeKind::Disc;
  s.cx = cx, s.cy = cy, s.r = r;
  return s;
}

Shape silhouette(double cx, double top, double height) {
  Shape s;
  s.kind = ShapeKind::Silhouette;
  s.cx = cx, s.top = top, s.height = height;
  return s;
}

Layer plane(int patch, TextureKind kind, uint64_t seed, Rgb tint, std::vector<Shape> mask = {}) {
  Layer L;
  L.patch = patch;
  L.texture = {kind, seed, band_limit_for_patch(patch), tint};
  L.mask = std::move(mask);
  return L;
}

Scene base(const PresetSize& size) {
  Scene s;
  s.grid = {size.mi, size.mi, 0, 0};
  s.rows = size.rows;
  s.cols = size.cols;
  return s;
}

Scene demo(const PresetSize& size) {
  // The foundation's embedded demo, byte for byte: hard edges, seeds 3, 2, 1.
  Scene s = base(size);
  const double R = size.rows, C = size.cols, cx = C / 2.0, cy = R / 2.0;
  s.layers = {
      plane(15, TextureKind::Glyphs, 3, {1.0, 0.75, 0.55}, {disc(cx * 1.35, cy * 0.95, R * 0.26)}),
      plane(11, TextureKind::Checker, 2, {0.55, 0.85, 1.0},
            {rect(C * 0.12, R * 0.2, C * 0.55, R * 0.8)}),
      plane(7, TextureKind::Noise, 1, {0.8, 1.0, 0.7})};
  for (Layer& L : s.layers) L.edge = Edge::Hard;
  return s;
}

const std::vector<std::pair<std::string, std::string>>& presets() {
  static const std::vector<std::pair<std::string, std::string>> list = {
      {"plane", "one textured plane at patch size 0.24 x MI (9 for 37-pixel MIs, 17 for 74)"},
      {"two-planes",
       "a textured disc at 0.30 x MI in front of a plane at 0.19 x MI (11 and 7 for 37)"},
      {"portrait",
       "a head-and-shoulders silhouette (0.30 x MI), a picture frame (0.24) and a wall (0.19)"},
      {"slanted", "one plane whose patch size runs from 0.19 to 0.30 x MI, left to right"},
      {"demo",
       "the embedded demo: layers at patch sizes 15 (disc), 11 (rectangle) and 7, hard edges"},
  };
  return list;
}

}  // namespace

int preset_patch(double mi, double fraction) {
  return std::max(1, 2 * int(std::floor((fraction * mi - 1) / 2 + 0.5)) + 1);
}

const std::vector<std::string>& preset_names() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> n;
    for (const auto& p : presets()) n.push_back(p.first);
    return n;
  }();
  return names;
}

const std::string& preset_description(const std::string& name) {
  for (const auto& p : presets())
    if (p.first == name) return p.second;
  throw InputError("preset '" + name +
                   "': unknown; valid: plane, two-planes, portrait, slanted, demo");
}

Scene make_preset(const std::string& name, const PresetSize& size) {
  preset_description(name);  // throws for unknown names
  // Checked before preset_patch converts fractions of the pitch to int.
  if (!std::isfinite(size.mi) || size.mi < 1 || size.mi > 4096)
    throw InputError("preset '" + name + "': mi " + fmt_num(size.mi) +
                     ": the micro-image pitch must be 1..4096 pixels");
  if (size.rows < 1 || size.cols < 1 || size.rows > 100000 || size.cols > 100000)
    throw InputError("preset '" + name + "': grid " + std::to_string(size.rows) + "x" +
                     std::to_string(size.cols) + ": rows and cols must be 1..100000");
  if (name == "demo") return demo(size);
  Scene s = base(size);
  const double R = size.rows, C = size.cols, mi = size.mi;
  const int back = preset_patch(mi, 0.19), mid = preset_patch(mi, 0.24),
            front = preset_patch(mi, 0.30);
  if (name == "plane") {
    s.layers = {plane(mid, TextureKind::Noise, 11, {1.0, 0.85, 0.7})};
  } else if (name == "two-planes") {
    s.layers = {
        plane(front, TextureKind::Glyphs, 12, {1.0, 0.8, 0.6}, {disc(C * 0.6, R * 0.5, R * 0.3)}),
        plane(back, TextureKind::Noise, 13, {0.75, 0.9, 1.0})};
  } else if (name == "portrait") {
    s.layers = {plane(front, TextureKind::Noise, 14, {1.0, 0.78, 0.62},
                      {silhouette(C * 0.6, R * 0.16, R * 0.56)}),
                plane(mid, TextureKind::Checker, 15, {0.6, 0.8, 1.0},
                      {rect(C * 0.06, R * 0.1, C * 0.36, R * 0.72)}),
                plane(back, TextureKind::Stripes, 16, {0.85, 0.95, 0.75})};
  } else {  // slanted
    Layer L = plane(back, TextureKind::Noise, 17, {0.9, 0.9, 1.0});
    L.slanted = true;
    L.patch_left = back;
    L.patch_right = front;
    s.layers = {L};
  }
  return s;
}

}  // namespace lf::synth
