#include "support/light_fields.hpp"

namespace lftest {

lf::LightField random_light_field(std::mt19937& rng, int rows, int cols, int mi_w, int mi_h,
                                  int channels, int bits) {
  std::uniform_real_distribution<double> u(0, 1);
  return light_field_from(cols * mi_w, rows * mi_h, channels, bits,
                          {double(mi_w), double(mi_h), 0, 0},
                          [&](int, int, int) { return u(rng); });
}

lf::LightField random_light_field_fractional(std::mt19937& rng, int channels, int bits) {
  std::uniform_real_distribution<double> u(0, 1);
  const double px = uniform(rng, 3, 14) + u(rng), py = uniform(rng, 3, 14) + u(rng);
  const double ox = 2 * u(rng), oy = 2 * u(rng);
  const int rows = uniform(rng, 1, 5), cols = uniform(rng, 1, 5);
  const int w = int(ox + cols * px) + 2 + uniform(rng, 0, 3),
            h = int(oy + rows * py) + 2 + uniform(rng, 0, 3);
  return light_field_from(w, h, channels, bits, {px, py, ox, oy},
                          [&](int, int, int) { return u(rng); });
}

}  // namespace lftest
