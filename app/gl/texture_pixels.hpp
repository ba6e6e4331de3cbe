#pragma once
// The pixels of a texture, prepared without GL so a worker thread can do it:
// level 0 in RGBA8 (opaque; grey becomes grey RGB) and every mipmap level as
// 2x2 box means, so the GPU can show any size at screen resolution. An image
// larger than max_size is box-filtered down by powers of two first.
#include <cstdint>
#include <vector>

#include "lfview/image/image.hpp"

namespace lfgl {

struct TextureLevel {
  int width = 0, height = 0;
  std::vector<uint8_t> rgba;
};

struct TexturePixels {
  int width = 0, height = 0;  // of the image given
  int reduction = 1;          // image pixels per texel of level 0
  std::vector<TextureLevel> levels;
  bool empty() const { return levels.empty(); }
};

// 16384 is what llvmpipe and current desktop GPUs allow; GlTexture checks
// the context's own limit (lfgl::max_texture_size()) when it uploads.
TexturePixels prepare_texture(const lf::Image& image, int max_size = 16384);
TexturePixels prepare_texture(const lf::ImageF& image, int max_size = 16384);

}  // namespace lfgl
