#pragma once
// The viewer's zoom and pan, kept free of GL so it can be tested.
// Every tab is placed in one "scene" whose unit is one micro image (MI): the
// raw lenslet image, a rendering with any patch size and the depth map line up,
// so all tabs and both halves of an A/B compare share one zoom and pan.
namespace lf {

class LensletGrid;

struct Vec2 {
  double x = 0, y = 0;
};

// Screen position = pan + scene * zoom, in pixels relative to the view's
// top-left corner.
struct ViewTransform {
  double zoom = 1;  // screen pixels per scene unit
  Vec2 pan;         // where scene point (0, 0) lands
  Vec2 to_screen(Vec2 scene) const { return {pan.x + scene.x * zoom, pan.y + scene.y * zoom}; }
  Vec2 to_scene(Vec2 screen) const {
    return {(screen.x - pan.x) / zoom, (screen.y - pan.y) / zoom};
  }
};

// The largest zoom that shows the whole scene (size in scene units) in the
// view, centred.
ViewTransform fit_view(Vec2 scene_size, Vec2 view_size);

// Zooms to `zoom` (clamped to [min_zoom, max_zoom]) keeping the scene point
// under `screen_point` where it is: the wheel zooms about the cursor.
ViewTransform zoom_about(const ViewTransform& t, Vec2 screen_point, double zoom, double min_zoom,
                         double max_zoom);

// Keeps part of the scene in sight: pans so that at least `margin` screen
// pixels of the scene rectangle stay inside the view on each axis.
ViewTransform keep_in_view(const ViewTransform& t, Vec2 scene_size, Vec2 view_size, double margin);

// How one image lies in the scene: image pixel = offset + scene * scale.
// The raw lenslet image has scale = MI pitch and offset = grid origin; a
// rendering with P x P cells has scale = P and offset 0.
struct ImagePlacement {
  Vec2 scale{1, 1}, offset;
  Vec2 to_image(Vec2 scene) const {
    return {offset.x + scene.x * scale.x, offset.y + scene.y * scale.y};
  }
  Vec2 to_scene(Vec2 image) const {
    return {(image.x - offset.x) / scale.x, (image.y - offset.y) / scale.y};
  }
};

ImagePlacement raw_placement(const LensletGrid& grid);
ImagePlacement cell_placement(double cell_size);

// Screen pixels per image pixel (horizontal) for a placement: the zoom
// factor the status bar shows. 1:1 means zoom == scale.x.
inline double pixel_zoom(const ViewTransform& t, const ImagePlacement& p) {
  return t.zoom / p.scale.x;
}

// The part of a width x height image that falls inside a view of view_size
// pixels, in image pixel coordinates, clipped to the image; empty if none.
// Drawing only this part means no GPU work for pixels nobody can see.
struct Rect {
  double x0 = 0, y0 = 0, x1 = 0, y1 = 0;
  bool empty() const { return x1 <= x0 || y1 <= y0; }
};
Rect visible_image_rect(const ViewTransform& t, const ImagePlacement& p, Vec2 view_size, int width,
                        int height);

// The image pixel under a screen point (floor of the mapped position); it may
// lie outside the image.
struct PixelPos {
  int x, y;
};
PixelPos pixel_under(const ViewTransform& t, const ImagePlacement& p, Vec2 screen_point);

}  // namespace lf
