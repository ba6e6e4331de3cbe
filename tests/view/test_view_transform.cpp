// The viewer's zoom/pan mathematics (core/lfview/view_transform.hpp).
#include <doctest/doctest.h>

#include "lfview/render/geometry.hpp"
#include "lfview/view/view_transform.hpp"

using lf::Vec2;

TEST_CASE("fit_view shows the whole scene, centred, at the largest zoom") {
  const lf::ViewTransform t = lf::fit_view({32, 24}, {640, 400});
  CHECK(t.zoom == doctest::Approx(400.0 / 24));
  const Vec2 tl = t.to_screen({0, 0}), br = t.to_screen({32, 24});
  CHECK(tl.y == doctest::Approx(0));
  CHECK(br.y == doctest::Approx(400));
  CHECK((tl.x + br.x) / 2 == doctest::Approx(320));  // centred horizontally
  CHECK(tl.x >= 0);
  CHECK(br.x <= 640);
}

TEST_CASE("to_scene inverts to_screen") {
  lf::ViewTransform t;
  t.zoom = 3.5;
  t.pan = {-12.25, 40};
  for (Vec2 p : {Vec2{0, 0}, Vec2{13.5, -2}, Vec2{1000, 7}}) {
    const Vec2 q = t.to_screen(t.to_scene(p));
    CHECK(q.x == doctest::Approx(p.x));
    CHECK(q.y == doctest::Approx(p.y));
  }
}

TEST_CASE("zoom_about keeps the scene point under the cursor fixed") {
  lf::ViewTransform t;
  t.zoom = 2;
  t.pan = {10, 20};
  const Vec2 cursor{123, 77};
  const Vec2 before = t.to_scene(cursor);
  const lf::ViewTransform z = lf::zoom_about(t, cursor, 5, 0.1, 100);
  CHECK(z.zoom == doctest::Approx(5));
  const Vec2 after = z.to_scene(cursor);
  CHECK(after.x == doctest::Approx(before.x));
  CHECK(after.y == doctest::Approx(before.y));
}

TEST_CASE("zoom_about clamps the zoom and still keeps the cursor point") {
  lf::ViewTransform t;
  const Vec2 cursor{50, 50};
  const lf::ViewTransform z = lf::zoom_about(t, cursor, 1e9, 0.5, 8);
  CHECK(z.zoom == 8);
  CHECK(z.to_scene(cursor).x == doctest::Approx(t.to_scene(cursor).x));
  CHECK(lf::zoom_about(t, cursor, 1e-9, 0.5, 8).zoom == 0.5);
}

TEST_CASE("keep_in_view stops the scene from being panned out of sight") {
  lf::ViewTransform t;
  t.zoom = 10;            // scene 10x10 units = 100x100 px
  t.pan = {-5000, 9000};  // far away
  const lf::ViewTransform k = lf::keep_in_view(t, {10, 10}, {400, 300}, 20);
  CHECK(k.pan.x == doctest::Approx(20 - 100));  // 20 px of the scene still visible at the left
  CHECK(k.pan.y == doctest::Approx(300 - 20));  // and at the bottom
  const lf::ViewTransform ok =
      lf::keep_in_view(lf::fit_view({10, 10}, {400, 300}), {10, 10}, {400, 300}, 20);
  CHECK(ok.pan.x == doctest::Approx(lf::fit_view({10, 10}, {400, 300}).pan.x));
}

TEST_CASE("raw and cell placements put the same MI at the same scene point") {
  const lf::LensletGrid g(745, 600, lf::GridSpec{74.5, 74.5, 3, 2});
  const lf::ImagePlacement raw = lf::raw_placement(g), sspb = lf::cell_placement(9);
  // Scene point (4.5, 2.5) is the middle of MI (2, 4).
  const Vec2 in_raw = raw.to_image({4.5, 2.5}), in_sspb = sspb.to_image({4.5, 2.5});
  CHECK(in_raw.x == doctest::Approx(3 + 4.5 * 74.5));
  CHECK(in_raw.y == doctest::Approx(2 + 2.5 * 74.5));
  CHECK(in_sspb.x == doctest::Approx(4 * 9 + 4.5));
  const Vec2 back = raw.to_scene(in_raw);
  CHECK(back.x == doctest::Approx(4.5));
}

TEST_CASE("pixel_zoom is 1 at one screen pixel per image pixel") {
  lf::ViewTransform t;
  t.zoom = 9;
  CHECK(lf::pixel_zoom(t, lf::cell_placement(9)) == doctest::Approx(1));
  CHECK(lf::pixel_zoom(t, lf::cell_placement(3)) == doctest::Approx(3));
}

TEST_CASE("visible_image_rect is the image part inside the view, clipped") {
  lf::ViewTransform t;
  t.zoom = 2;  // cell 1: 2 screen px per image px
  t.pan = {-100, 50};
  const lf::Rect r = lf::visible_image_rect(t, lf::cell_placement(1), {400, 300}, 1000, 80);
  CHECK(r.x0 == doctest::Approx(50));
  CHECK(r.x1 == doctest::Approx(250));
  CHECK(r.y0 == doctest::Approx(0));
  CHECK(r.y1 == doctest::Approx(80));  // clipped to the image height
  t.pan = {5000, 0};
  CHECK(lf::visible_image_rect(t, lf::cell_placement(1), {400, 300}, 1000, 80).empty());
}

TEST_CASE("pixel_under floors the mapped position, negative outside the image") {
  lf::ViewTransform t;
  t.zoom = 4;
  t.pan = {10, 10};
  const lf::PixelPos p = lf::pixel_under(t, lf::cell_placement(1), {17.9, 10});
  CHECK(p.x == 1);
  CHECK(p.y == 0);
  CHECK(lf::pixel_under(t, lf::cell_placement(1), {9, 9}).x == -1);
}
