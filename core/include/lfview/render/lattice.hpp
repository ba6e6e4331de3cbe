#pragma once
// A micro-lens lattice as calibration files and `lfview calibrate` describe
// it (one MI centre, the pitches and the angle of the lattice), turned into
// lfview's camera: the index origin MI (0, 0) and the stagger parity chosen so
// that the grid holds the most whole MIs (docs/camera-format.md, "Calibration
// files"; docs/hexagonal-and-rotated-grids.md 1).
#include <array>

#include "lfview/render/camera.hpp"

namespace lf {

struct Lattice {
  GridLayout layout = GridLayout::Rectangular;
  Stagger stagger = Stagger::Rows;
  // Pitches of the unrotated lattice (docs/hexagonal-and-rotated-grids.md 1).
  double pitch_x = 0, pitch_y = 0;
  // Degrees, lfview's sign (clockwise as displayed); any angle: to_camera
  // folds it into -45..45 (hexagonal: -15..15 by the lattice's symmetry).
  double rotation = 0;
  PointD centre;  // the centre of one MI, pixel-centre coordinates
  bool flip = false;
  // Three lens types: the type at pattern step k = 0, 1, 2 from `centre`
  // along its row (section 8's pattern, step 0 at `centre`).
  int lens_types = 1;
  std::array<int, 3> types_from_centre{0, 1, 2};
};

// The same lattice with its rotation folded into the camera's range: a
// rectangular lattice turned by 90 degrees swaps its pitches, a hexagonal one
// turned by 30 degrees (mod 60) changes its stagger.
Lattice fold_rotation(Lattice lattice);

// The camera of the lattice for a W x H image: MI (0, 0) and the parity chosen
// to keep the most whole MIs. Throws InputError (naming `source`) when no MI
// fits.
Camera lattice_camera(const Lattice& lattice, int image_width, int image_height,
                      const std::string& source);

// The lattice a camera describes (its MI (0, 0) as the centre).
Lattice camera_lattice(const LensletGrid& grid, bool flip);

}  // namespace lf
