#pragma once
// Scenes for the disparity, DM and DB tests: random with a seed, shifted
// (constant disparity, the thesis's fig. 32), flat.
#include <cstdint>
#include <functional>
#include <random>

#include "lfview/render/disparity.hpp"
#include "lfview/render/geometry.hpp"
#include "lfview/synth/demo.hpp"

namespace lftest {

// A rows x cols grid of n x n MIs whose pixel (r, c) of MI (i, j) is
// value(i, j, r, c, channel) in native units.
inline lf::LightField scene_from(int rows, int cols, int n, int channels, int bits,
                                 const std::function<int(int, int, int, int, int)>& value) {
  lf::LightField lf;
  lf.image = lf::Image(cols * n, rows * n, channels, bits);
  for (int i = 0; i < rows; ++i)
    for (int j = 0; j < cols; ++j)
      for (int r = 0; r < n; ++r)
        for (int c = 0; c < n; ++c)
          for (int ch = 0; ch < channels; ++ch) {
            const size_t k = (size_t(i * n + r) * lf.image.width() + (j * n + c)) * channels + ch;
            const int v = value(i, j, r, c, ch);
            if (bits == 16)
              lf.image.data16()[k] = uint16_t(v);
            else
              lf.image.data8()[k] = uint8_t(v);
          }
  lf.grid = lf::LensletGrid(cols * n, rows * n, lf::GridSpec{double(n), double(n), 0, 0});
  return lf;
}

// Independent uniform samples.
inline lf::LightField random_scene(int rows, int cols, int n, int channels, int bits,
                                   uint32_t seed) {
  std::mt19937 rng(seed);
  const int top = bits == 16 ? 65535 : 255;
  std::uniform_int_distribution<int> dist(0, top);
  return scene_from(rows, cols, n, channels, bits,
                    [&](int, int, int, int, int) { return dist(rng); });
}

// A deterministic pseudo-random texture value at integer point (x, y).
inline int texture_value(int x, int y, int ch, int top) {
  uint64_t h = uint64_t(x + 1000) * 0x9e3779b97f4a7c15ull ^
               uint64_t(y + 1000) * 0xc2b2ae3d27d4eb4full ^
               uint64_t(ch + 7) * 0x165667b19e3779f9ull;
  h ^= h >> 29;
  h *= 0xbf58476d1ce4e5b9ull;
  h ^= h >> 32;
  return int(h % uint64_t(top + 1));
}

// Every MI sees one textured plane, its neighbours shifted by `shift` pixels:
// MI (i, j) pixel (r, c) = texture(c + shift*j, r + shift*i) - a scene of
// constant disparity `shift` (the thesis's fig. 32-35 example with shift 1).
inline lf::LightField shifted_scene(int rows, int cols, int n, int shift, int channels = 3,
                                    int bits = 8) {
  const int top = bits == 16 ? 65535 : 255;
  return scene_from(rows, cols, n, channels, bits, [&](int i, int j, int r, int c, int ch) {
    return texture_value(c + shift * j, r + shift * i, ch, top);
  });
}

inline lf::LightField flat_scene(int rows, int cols, int n, int value = 128) {
  return scene_from(rows, cols, n, 3, 8, [&](int, int, int, int, int) { return value; });
}

// The fast paths' tolerance against the double references (spec): half an
// 8-bit step.
constexpr double kHalfStep = 0.5 / 255;

// A point of view (pov_row, pov_col) and flip.
inline lf::ViewParams view(int r, int c, bool flip) {
  lf::ViewParams v;
  v.pov_row = r;
  v.pov_col = c;
  v.flip = flip;
  return v;
}

// A rows x cols patch-size map with every K drawn uniformly from 0..kmax.
inline lf::DisparityMap random_map(int rows, int cols, int kmax, uint32_t seed) {
  std::mt19937 rng(seed);
  std::uniform_int_distribution<int> dist(0, kmax);
  lf::DisparityMap k(rows, cols);
  for (int& v : k.k) v = dist(rng);
  return k;
}

}  // namespace lftest
