#pragma once
// The embedded demo light field: generated in code, so `lfview ... demo` needs
// no file. Three textured layers at patch sizes 7 (background), 11 and 15:
// the "demo" preset of lfview/synth.hpp.
#include "lfview/render/geometry.hpp"

namespace lf {

struct DemoSize {
  int mi = 37;    // pixels per micro image (the thesis's 74, halved)
  int rows = 24;  // the thesis's 72 x 96 grid, scaled by 1/3
  int cols = 32;
};

LightField make_demo_light_field(const DemoSize& size = {});

}  // namespace lf
