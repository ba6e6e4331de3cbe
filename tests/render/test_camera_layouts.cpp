// The camera model's layouts (docs/hexagonal-and-rotated-grids.md 1): where
// each MI of a hexagonal or rotated grid lies, which MIs the grid holds, the
// lens types, and the camera file's new keys; rectangular cameras unchanged.
#include <doctest/doctest.h>

#include <cmath>
#include <functional>
#include <optional>
#include <random>
#include <set>
#include <vector>

#include "lfview/render/camera.hpp"
#include "lfview/render/lattice.hpp"
#include "lfview/util/error.hpp"
#include "support/input_error.hpp"

namespace {

using lftest::error_of;

lf::GridSpec hex_rows(double d, double ox, double oy) {
  lf::GridSpec s;
  s.layout = lf::GridLayout::Hexagonal;
  lf::regular_hex_pitch(lf::Stagger::Rows, d, s.pitch_x, s.pitch_y);
  s.origin_x = ox;
  s.origin_y = oy;
  return s;
}

}  // namespace

TEST_CASE("grid layouts: a rectangular unrotated spec keeps the spec's placement and grid") {
  const lf::GridSpec s{74.56, 74.47, 3.3, 1.7};
  CHECK(s.rectilinear());
  const lf::LensletGrid g(2000, 1500, s);
  for (int i = 0; i < g.rows(); ++i)
    for (int j = 0; j < g.cols(); ++j) {
      CHECK(g.mi_left(i, j) == int(std::floor(3.3 + j * 74.56 + 0.5)));
      CHECK(g.mi_top(i, j) == g.mi_top(i));
    }
  CHECK(g.rows() == 20);
  CHECK(g.cols() == 26);
  // The MI centre: the lattice point plus half the pitch, less half a pixel.
  CHECK(g.mi_centre(0, 0).x == doctest::Approx(3.3 + 36.78));
}

TEST_CASE("grid layouts: hexagonal rows staggered, odd or even shifted, and columns") {
  const lf::LensletGrid g(400, 300, hex_rows(23.2, 1, 2));
  CHECK(g.mi_width() == 23);
  CHECK(g.mi_height() == 23);
  CHECK(g.shifted(0) == 0);
  CHECK(g.shifted(1) == 1);
  CHECK(g.lattice_point(1, 0).x == doctest::Approx(1 + 11.6));
  CHECK(g.lattice_point(1, 0).y == doctest::Approx(2 + 23.2 * std::sqrt(3.0) / 2));
  CHECK(g.mi_left(1, 2) == int(std::floor(1 + 2 * 23.2 + 11.6 + 0.5)));
  // Every MI of the rectangle of indices fits, and one more column does not in some row.
  bool one_more_fits = true;
  for (int i = 0; i < g.rows(); ++i) {
    for (int j = 0; j < g.cols(); ++j) {
      CHECK(g.mi_left(i, j) >= 0);
      CHECK(g.mi_left(i, j) + g.mi_width() <= 400);
      CHECK(g.mi_top(i, j) + g.mi_height() <= 300);
    }
    one_more_fits = one_more_fits && g.mi_left(i, g.cols()) + g.mi_width() <= 400;
  }
  CHECK_FALSE(one_more_fits);
  CHECK(g.rows() == 14);  // 2 + 13 * 20.09 + 23 <= 300

  lf::GridSpec even = hex_rows(23.2, 12.6, 2);
  even.shift_odd = false;
  const lf::LensletGrid e(400, 300, even);
  CHECK(e.shifted(0) == 1);
  CHECK(e.lattice_point(0, 0).x == doctest::Approx(12.6 + 11.6));
  CHECK(e.lattice_point(1, 0).x == doctest::Approx(12.6));

  lf::GridSpec cols = hex_rows(23.2, 1, 2);
  cols.stagger = lf::Stagger::Columns;
  lf::regular_hex_pitch(lf::Stagger::Columns, 23.2, cols.pitch_x, cols.pitch_y);
  const lf::LensletGrid c(400, 300, cols);
  CHECK(c.lattice_point(0, 1).y == doctest::Approx(2 + 11.6));
  CHECK(c.lattice_point(0, 1).x == doctest::Approx(1 + 23.2 * std::sqrt(3.0) / 2));
  CHECK(c.mi_width() == 23);
}

TEST_CASE("grid layouts: a rotated grid turns about MI (0, 0) and keeps the largest rectangle") {
  lf::GridSpec s{30, 30, 40, 40};
  s.rotation = 2;
  const lf::LensletGrid g(640, 480, s);
  const double t = 2 * M_PI / 180;
  CHECK(g.lattice_point(0, 5).x == doctest::Approx(40 + 150 * std::cos(t)));
  CHECK(g.lattice_point(0, 5).y == doctest::Approx(40 + 150 * std::sin(t)));
  CHECK(g.lattice_point(3, 0).x == doctest::Approx(40 - 90 * std::sin(t)));
  for (int i = 0; i < g.rows(); ++i)
    for (int j = 0; j < g.cols(); ++j) {
      CHECK(g.mi_top(i, j) + 30 <= 480);
      CHECK(g.mi_left(i, j) + 30 <= 640);
    }
  // Turned clockwise, the rows run down to the right: row 0 keeps 20 MIs,
  // but the last rows lose their right end, so the best rectangle is shorter.
  CHECK(g.cols() >= 18);
  CHECK(g.rows() >= 12);
  CHECK(long(g.rows()) * g.cols() >= 12 * 18);
  s.rotation = 46;
  CHECK(error_of([&] { lf::LensletGrid(640, 480, s); }).find("-45..45") != std::string::npos);
}

// The rectangle of MIs a grid holds (docs/hexagonal-and-rotated-grids.md 1.2)
// by the plain scan: each row's MIs counted one by one while they fit.
std::pair<int, int> scanned_rows_cols(const lf::LensletGrid& g, int width, int height) {
  auto fits = [&](int i, int j) {
    const int x = g.mi_left(i, j), y = g.mi_top(i, j);
    return x >= 0 && y >= 0 && x + g.mi_width() <= width && y + g.mi_height() <= height;
  };
  std::vector<int> n;
  for (int i = 0; i < width + height + 2; ++i) {
    int k = 0;
    while (k < width + height + 2 && fits(i, k)) ++k;
    if (k == 0) break;
    n.push_back(k);
  }
  long best = 0;
  int rows = 0, cols = 0, least = 1 << 30;
  for (size_t r = 1; r <= n.size(); ++r) {
    least = std::min(least, n[r - 1]);
    if (long(r) * least >= best) best = long(r) * least, rows = int(r), cols = least;
  }
  return {rows, cols};
}

TEST_CASE("grid layouts: the rows and columns held equal the plain scan's, random grids") {
  std::mt19937 rng(17);
  std::uniform_real_distribution<double> unit(0, 1);
  for (int trial = 0; trial < 300; ++trial) {
    const int w = 40 + int(unit(rng) * 400), h = 40 + int(unit(rng) * 400);
    lf::GridSpec s;
    s.layout = trial % 3 ? lf::GridLayout::Hexagonal : lf::GridLayout::Rectangular;
    s.stagger = trial % 2 ? lf::Stagger::Rows : lf::Stagger::Columns;
    s.shift_odd = trial % 4 < 2;
    s.pitch_x = 3 + unit(rng) * 30;
    s.pitch_y = s.pitch_x * (0.8 + 0.4 * unit(rng));
    s.origin_x = (unit(rng) - 0.3) * s.pitch_x;
    s.origin_y = (unit(rng) - 0.3) * s.pitch_y;
    s.rotation = trial % 5 == 0 ? (unit(rng) - 0.5) * 90 : (unit(rng) - 0.5) * 10;
    if (s.layout == lf::GridLayout::Rectangular && trial % 7 == 0) s.rotation = 0.5;
    std::optional<lf::LensletGrid> g;
    try {
      g.emplace(w, h, s);
    } catch (const lf::InputError&) {
      continue;  // no whole MI fits: nothing to compare
    }
    const std::pair<int, int> scanned = scanned_rows_cols(*g, w, h);
    INFO("trial " << trial << ": " << w << "x" << h << ", pitch " << s.pitch_x << "x" << s.pitch_y
                  << ", origin " << s.origin_x << "," << s.origin_y << ", rotation " << s.rotation);
    CHECK(g->rows() == scanned.first);
    CHECK(g->cols() == scanned.second);
  }
}

TEST_CASE("lens types: no two hexagonal neighbours share a type, each type every third MI") {
  for (bool odd : {true, false})
    for (lf::Stagger st : {lf::Stagger::Rows, lf::Stagger::Columns}) {
      lf::GridSpec s = hex_rows(20, 15, 15);
      s.stagger = st;
      lf::regular_hex_pitch(st, 20, s.pitch_x, s.pitch_y);
      s.shift_odd = odd;
      s.lens_types = 3;
      s.first_types = {2, 0, 1};
      const lf::LensletGrid g(400, 300, s);
      CHECK(g.lens_type(0, 0) == 2);
      CHECK(g.lens_type(st == lf::Stagger::Rows ? 0 : 1, st == lf::Stagger::Rows ? 1 : 0) == 0);
      // Neighbours: MI centres one diameter apart.
      for (int i = 0; i < g.rows(); ++i)
        for (int j = 0; j < g.cols(); ++j)
          for (int a = std::max(0, i - 1); a <= std::min(g.rows() - 1, i + 1); ++a)
            for (int b = std::max(0, j - 1); b <= std::min(g.cols() - 1, j + 1); ++b) {
              if (a == i && b == j) continue;
              const lf::PointD p = g.mi_centre(i, j), q = g.mi_centre(a, b);
              if (std::fabs(std::hypot(p.x - q.x, p.y - q.y) - 20) < 0.01) {
                CAPTURE(i);
                CAPTURE(j);
                CHECK(g.lens_type(i, j) != g.lens_type(a, b));
              }
            }
    }
  lf::GridSpec bad = hex_rows(20, 0, 0);
  bad.lens_types = 3;
  bad.first_types = {0, 0, 1};
  CHECK(error_of([&] { lf::LensletGrid(400, 300, bad); }).find("permutation") != std::string::npos);
}

TEST_CASE("camera file: layout, stagger, shifted, rotation and lens_types round-trip") {
  lf::Camera c;
  c.grid = hex_rows(23.2, 3.5, 4.25);
  c.grid.stagger = lf::Stagger::Columns;
  c.grid.shift_odd = false;
  c.grid.rotation = -1.25;
  c.grid.lens_types = 3;
  c.grid.first_types = {1, 2, 0};
  c.flip = true;
  const nlohmann::json j = lf::camera_to_json(c);
  CHECK(j["layout"] == "hexagonal");
  CHECK(lf::camera_from_json(j, "") == c);
  // A rectangular camera writes what it always wrote.
  const lf::Camera r{{74.5, 74.5, 1, 2}, false};
  CHECK(lf::camera_to_json(r).size() == 3);
  // One number for a hexagonal pitch is the lens diameter.
  const lf::Camera h =
      lf::camera_from_json(nlohmann::json{{"layout", "hexagonal"}, {"mi_pitch", 30}}, "");
  CHECK(h.grid.pitch_x == 30);
  CHECK(h.grid.pitch_y == doctest::Approx(15 * std::sqrt(3.0)));
  // Bad values name the key and what is valid.
  CHECK(error_of([] {
          lf::camera_from_json(nlohmann::json{{"mi_pitch", 9}, {"layout", "hex"}}, "c");
        }).find("c: layout 'hex': unknown layout; valid: rectangular, hexagonal") == 0);
  CHECK(error_of([] {
          lf::camera_from_json(nlohmann::json{{"mi_pitch", 9}, {"stagger", "rows"}}, "c");
        }).find("c: stagger: only for") == 0);
  CHECK(error_of([] {
          lf::camera_from_json(nlohmann::json{{"mi_pitch", 9}, {"rotation", 90}}, "c");
        }).find("c: rotation: expected a number -45..45, got 90") == 0);
  CHECK(error_of([] {
          lf::camera_from_json(nlohmann::json{{"mi_pitch", 9}, {"lens_types", {0, 1, 1}}}, "c");
        }).find("c: lens_types: expected a permutation of 0, 1, 2") == 0);
  CHECK(error_of([] {
          lf::camera_from_json(nlohmann::json{{"mi_pitch", 9}, {"grid_origin", {-1, 0}}}, "c");
        }).find("c: grid_origin") == 0);
}

TEST_CASE("lattice: the camera of a lattice holds its centre, with the most MIs") {
  lf::Lattice l;
  l.layout = lf::GridLayout::Hexagonal;
  lf::regular_hex_pitch(lf::Stagger::Rows, 25, l.pitch_x, l.pitch_y);
  l.centre = {301.25, 222.5};
  l.rotation = 61;  // a regular hexagon turned by 60 degrees is itself: 1 degree left
  const lf::Camera c = lf::lattice_camera(l, 640, 480, "test");
  CHECK(c.grid.rotation == doctest::Approx(1));
  CHECK(c.grid.stagger == lf::Stagger::Rows);
  const lf::LensletGrid g(640, 480, c.grid);
  double nearest = 1e9;
  for (int i = 0; i < g.rows(); ++i)
    for (int j = 0; j < g.cols(); ++j)
      nearest =
          std::min(nearest, std::hypot(g.mi_centre(i, j).x - 301.25, g.mi_centre(i, j).y - 222.5));
  CHECK(nearest < 1e-9);
  // 90 degrees: the other stagger, pitches swapped.
  l.rotation = 89.5;
  const lf::Camera t = lf::lattice_camera(l, 640, 480, "test");
  CHECK(t.grid.stagger == lf::Stagger::Columns);
  CHECK(t.grid.rotation == doctest::Approx(-0.5));
  CHECK(t.grid.pitch_y == doctest::Approx(25));
}
