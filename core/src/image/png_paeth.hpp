#pragma once
// The PNG Paeth predictor (PNG specification, 9.4), shared by the decoder and
// the encoder; written without a branch on p so that loops over it vectorise.
#include <cstdint>
#include <cstdlib>

namespace lf::detail {

inline uint8_t paeth(int a, int b, int c) {
  const int pa = std::abs(b - c), pb = std::abs(a - c), pc = std::abs(a + b - 2 * c);
  const int bc = pb <= pc ? b : c;
  return uint8_t(pa <= pb && pa <= pc ? a : bc);
}

}  // namespace lf::detail
