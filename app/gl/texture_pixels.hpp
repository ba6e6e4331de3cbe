#pragma once
// The pixels of a texture, prepared without GL so a worker thread can do it:
// level 0 in RGBA8 (opaque; grey becomes grey RGB) and every mipmap level as
// 2x2 box means, so the GPU can show any size at screen resolution. An image
// larger than max_size is box-filtered down by powers of two first.
#include <cstdint>
#include <vector>

#include "lfview/image/image.hpp"
#include "lfview/render/algorithms.hpp"

namespace lfgl {

struct TextureLevel {
  int width = 0, height = 0;
  lf::PixelVector<uint8_t> rgba;  // resize() leaves it unset: every texel is written
};

struct TexturePixels {
  int width = 0, height = 0;  // of the image given
  int reduction = 1;          // image pixels per texel of level 0
  std::vector<TextureLevel> levels;
  // Only level 0 is given: GlTexture::upload builds the mipmaps on the GPU.
  bool gpu_mipmaps = false;
  bool empty() const { return levels.empty(); }
};

// 16384 is what llvmpipe and current desktop GPUs allow; GlTexture checks
// the context's own limit (lfgl::max_texture_size()) when it uploads.
TexturePixels prepare_texture(const lf::Image& image, int max_size = 16384);
TexturePixels prepare_texture(const lf::ImageF& image, int max_size = 16384);

// The fast rendering straight into level 0 (RGBA8: exactly lf::quantize of
// the float rendering, so 1:1 shows the rendering), mipmaps left to the GPU.
// A rendering larger than max_size falls back to prepare_texture.
TexturePixels render_texture(const lf::LightField& lf, const lf::RenderSettings& settings,
                             int max_size = 16384);

}  // namespace lfgl
