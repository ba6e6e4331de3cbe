#pragma once
// Small light fields built in code for tests: hand-made schematic ones (the
// thesis's figures) and random ones for fast-vs-reference comparisons.
#include <cstdint>
#include <random>

#include "lfview/render/geometry.hpp"

namespace lftest {

// A light field of rows x cols MIs of mi_h x mi_w pixels, integer tiling,
// with every sample drawn uniformly at random.
lf::LightField random_light_field(std::mt19937& rng, int rows, int cols, int mi_w, int mi_h,
                                  int channels, int bits);

// Same image, any grid: random pitch (maybe fractional) and origin.
lf::LightField random_light_field_fractional(std::mt19937& rng, int channels, int bits);

// A light field whose every pixel is given by value(x, y, c) in [0, 1].
template <class F>
lf::LightField light_field_from(int width, int height, int channels, int bits, lf::GridSpec spec,
                                F value) {
  lf::LightField lf;
  lf.image = lf::Image(width, height, channels, bits);
  for (int y = 0; y < height; ++y)
    for (int x = 0; x < width; ++x)
      for (int c = 0; c < channels; ++c) lf.image.set(x, y, c, value(x, y, c));
  lf.grid = lf::LensletGrid(width, height, spec);
  return lf;
}

inline int uniform(std::mt19937& rng, int lo, int hi) {
  return std::uniform_int_distribution<int>(lo, hi)(rng);
}

}  // namespace lftest
