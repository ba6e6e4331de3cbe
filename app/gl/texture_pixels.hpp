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
  // Level 0 is the rendering itself (render_texture): the viewer keeps it
  // for the status bar's pixel values instead of a float image.
  bool rendered = false;
  bool empty() const { return levels.empty(); }
};

// 16384 is what llvmpipe and current desktop GPUs allow; GlTexture checks
// the context's own limit (lfgl::max_texture_size()) when it uploads.
TexturePixels prepare_texture(const lf::Image& image, int max_size = 16384);
TexturePixels prepare_texture(const lf::ImageF& image, int max_size = 16384);

// The fast rendering straight into level 0 (RGBA8: exactly lf::quantize of
// the float rendering, so 1:1 shows the rendering), then the mipmap levels
// as prepare_texture's (on the worker, in parallel: glGenerateMipmap on the
// UI thread took 6-50 ms of llvmpipe per change at thesis size, the whole
// upload with these levels under 1 ms). A rendering larger than max_size
// falls back to prepare_texture.
TexturePixels render_texture(const lf::LightField& lf, const lf::RenderSettings& settings,
                             int max_size = 16384);

}  // namespace lfgl
