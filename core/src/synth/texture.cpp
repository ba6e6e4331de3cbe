#include "lfview/synth/texture.hpp"

#include <algorithm>
#include <cmath>

#include "lfview/util/error.hpp"

namespace lf {
namespace {

uint64_t mix(uint64_t x) {  // splitmix64 finaliser: a good integer hash
  x += 0x9e3779b97f4a7c15ull;
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ull;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebull;
  return x ^ (x >> 31);
}

double lattice(uint64_t seed, int64_t ix, int64_t iy, int channel) {
  uint64_t h = mix(seed ^ mix(uint64_t(ix) * 0x632be59bd9b4e019ull ^
                              mix(uint64_t(iy) + 0x1234567ull * (channel + 1))));
  return double(h >> 11) * (1.0 / 9007199254740992.0);
}

double smooth(double t) {
  return t * t * t * (t * (t * 6 - 15) + 10);
}

// Value noise of one octave at lattice frequency 1, in [0, 1].
double value_noise(uint64_t seed, double x, double y, int channel) {
  const double fx = std::floor(x), fy = std::floor(y);
  const int64_t ix = int64_t(fx), iy = int64_t(fy);
  const double tx = smooth(x - fx), ty = smooth(y - fy);
  const double a = lattice(seed, ix, iy, channel), b = lattice(seed, ix + 1, iy, channel);
  const double c = lattice(seed, ix, iy + 1, channel), d = lattice(seed, ix + 1, iy + 1, channel);
  return (a + (b - a) * tx) * (1 - ty) + (c + (d - c) * tx) * ty;
}

// Multi-octave noise whose highest octave stays below max_frequency.
double fractal(uint64_t seed, double x, double y, int channel, double max_frequency) {
  double sum = 0, norm = 0, amp = 1;
  for (double f = 1.0; f <= max_frequency + 1e-9; f *= 2, amp *= 0.6) {
    sum += amp * value_noise(seed + uint64_t(f * 977), x * f, y * f, channel);
    norm += amp;
  }
  if (norm == 0) return value_noise(seed, x * max_frequency, y * max_frequency, channel);
  return sum / norm;
}

}  // namespace

const std::vector<std::string>& texture_kind_names() {
  static const std::vector<std::string> names = {"noise",  "stripes", "checker",
                                                 "glyphs", "rings",   "constant"};
  return names;
}

std::string texture_kind_name(TextureKind kind) {
  return texture_kind_names()[int(kind)];
}

TextureKind parse_texture_kind(const std::string& name, const std::string& what) {
  const auto& names = texture_kind_names();
  auto it = std::find(names.begin(), names.end(), name);
  if (it == names.end())
    throw InputError(what + " '" + name +
                     "': unknown texture; valid: noise, stripes, checker, glyphs, rings, constant");
  return TextureKind(it - names.begin());
}

Rgb sample_texture(const Texture& t, double x, double y) {
  if (t.kind == TextureKind::Constant)
    return {std::clamp(t.tint[0], 0.0, 1.0), std::clamp(t.tint[1], 0.0, 1.0),
            std::clamp(t.tint[2], 0.0, 1.0)};
  const double f = std::max(t.max_frequency, 0.25);
  Rgb rgb{};
  for (int ch = 0; ch < 3; ++ch) {
    double base = fractal(t.seed, x, y, ch, f);
    double v = base;
    switch (t.kind) {
      case TextureKind::Noise:
        v = base;
        break;
      case TextureKind::Stripes:  // soft sinusoidal stripes at half the band limit, with noise
        v = 0.5 + 0.35 * std::sin(2 * M_PI * (x + 0.3 * y) * f * 0.5) + 0.3 * (base - 0.5);
        break;
      case TextureKind::Checker: {  // a checker softened to stay band-limited
        double s = std::sin(M_PI * x * f * 0.5) * std::sin(M_PI * y * f * 0.5);
        v = 0.5 + 0.4 * std::tanh(3 * s) + 0.2 * (base - 0.5);
        break;
      }
      case TextureKind::Glyphs: {  // blobs thresholded smoothly: text-like marks
        double n = fractal(t.seed + 99, x, y, 0, f);
        v = 0.85 - 0.7 / (1 + std::exp(-(n - 0.55) * 18)) + 0.15 * (base - 0.5);
        break;
      }
      case TextureKind::Rings: {  // concentric rings around the origin at half the band limit
        const double d = std::hypot(x - 0.37, y - 0.61);
        v = 0.5 + 0.35 * std::cos(2 * M_PI * d * f * 0.5 + ch) + 0.25 * (base - 0.5);
        break;
      }
      case TextureKind::Constant:
        break;
    }
    rgb[ch] = std::clamp(v * t.tint[ch], 0.0, 1.0);
  }
  return rgb;
}

}  // namespace lf
