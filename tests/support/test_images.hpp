#pragma once
// Small images for the image I/O tests: random samples, and exact comparison.
#include <algorithm>
#include <cstdint>
#include <random>

#include "lfview/image/image.hpp"

namespace lftest {

// Uniformly random samples of the given shape (incompressible).
inline lf::Image random_image(int w, int h, int c, int bits, unsigned seed) {
  std::mt19937 rng(seed);
  lf::Image im(w, h, c, bits);
  for (size_t i = 0; i < im.sample_count(); ++i)
    if (bits == 16)
      im.data16()[i] = uint16_t(rng());
    else
      im.data8()[i] = uint8_t(rng());
  return im;
}

// Same shape, depth and every sample.
inline bool same(const lf::Image& a, const lf::Image& b) {
  if (a.width() != b.width() || a.height() != b.height() || a.channels() != b.channels() ||
      a.bits() != b.bits())
    return false;
  return a.bits() == 16 ? std::equal(a.data16(), a.data16() + a.sample_count(), b.data16())
                        : std::equal(a.data8(), a.data8() + a.sample_count(), b.data8());
}

}  // namespace lftest
