#include "lfview/view/view_transform.hpp"

#include <algorithm>
#include <cmath>

#include "lfview/render/geometry.hpp"

namespace lf {

ViewTransform fit_view(Vec2 scene, Vec2 view) {
  ViewTransform t;
  if (scene.x <= 0 || scene.y <= 0 || view.x <= 0 || view.y <= 0) return t;
  t.zoom = std::min(view.x / scene.x, view.y / scene.y);
  t.pan = {(view.x - scene.x * t.zoom) / 2, (view.y - scene.y * t.zoom) / 2};
  return t;
}

ViewTransform zoom_about(const ViewTransform& t, Vec2 p, double zoom, double min_zoom,
                         double max_zoom) {
  ViewTransform r;
  r.zoom = std::clamp(zoom, min_zoom, max_zoom);
  const Vec2 s = t.to_scene(p);  // this scene point stays under p
  r.pan = {p.x - s.x * r.zoom, p.y - s.y * r.zoom};
  return r;
}

ViewTransform keep_in_view(const ViewTransform& t, Vec2 scene, Vec2 view, double margin) {
  ViewTransform r = t;
  auto clamp_axis = [&](double& pan, double extent, double view_extent) {
    const double size = extent * t.zoom, m = std::min(margin, size);
    // The scene spans [pan, pan + size]; keep m pixels of it in [0, view_extent].
    pan = std::clamp(pan, m - size, view_extent - m);
  };
  clamp_axis(r.pan.x, scene.x, view.x);
  clamp_axis(r.pan.y, scene.y, view.y);
  return r;
}

ImagePlacement raw_placement(const LensletGrid& g) {
  return {{g.spec().pitch_x, g.spec().pitch_y}, {g.spec().origin_x, g.spec().origin_y}};
}

ImagePlacement cell_placement(double cell) {
  return {{cell, cell}, {0, 0}};
}

Rect visible_image_rect(const ViewTransform& t, const ImagePlacement& p, Vec2 view, int width,
                        int height) {
  const Vec2 a = p.to_image(t.to_scene({0, 0})), b = p.to_image(t.to_scene(view));
  Rect r{std::max(0.0, std::min(a.x, b.x)), std::max(0.0, std::min(a.y, b.y)),
         std::min(double(width), std::max(a.x, b.x)), std::min(double(height), std::max(a.y, b.y))};
  if (r.empty()) return {};
  return r;
}

PixelPos pixel_under(const ViewTransform& t, const ImagePlacement& p, Vec2 screen) {
  const Vec2 q = p.to_image(t.to_scene(screen));
  return {int(std::floor(q.x)), int(std::floor(q.y))};
}

}  // namespace lf
