#pragma once
// Deterministic procedural colour textures in world coordinates (one unit =
// one micro-image pitch), band-limited so that a layer sampled at P pixels per
// unit does not alias (shared/spec/synthetic.md, "Textures").
#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace lf {

using Rgb = std::array<double, 3>;

// Constant is the flat tint: no texture at all (stress tests, saturated images).
enum class TextureKind { Noise, Stripes, Checker, Glyphs, Rings, Constant };

// "noise", "stripes", "checker", "glyphs", "rings", "constant"; parse throws
// InputError naming `what` and the valid names.
std::string texture_kind_name(TextureKind kind);
TextureKind parse_texture_kind(const std::string& name, const std::string& what);
const std::vector<std::string>& texture_kind_names();

struct Texture {
  TextureKind kind = TextureKind::Noise;
  uint64_t seed = 1;
  double max_frequency = 2.0;  // highest frequency, cycles per world unit
  Rgb tint{1.0, 1.0, 1.0};     // per-channel gain (values above 1 saturate)
};

// The texture's colour at world point (x, y), each channel in [0, 1].
Rgb sample_texture(const Texture& texture, double x, double y);

// Band limit for a layer of patch size P: a safe fraction of Nyquist (P / 2).
inline double band_limit_for_patch(int patch) {
  return patch / 4.0;
}

}  // namespace lf
