#pragma once
// An OpenGL texture holding an lf::Image or lf::ImageF for ImGui to draw
// (ImGui::Image / ImDrawList::AddImage take id()). Uploads convert to RGBA8
// (in parallel) and come with mipmaps built on the CPU (renderings straight
// into RGBA8 on the worker, render_texture), the texture updated in place
// with glTexSubImage2D when its levels keep their sizes (or those of a kept
// spare, GlTexture(spare_sizes)); so the GPU shows any
// size at screen resolution: zoomed out it
// samples a smaller level, zoomed in it magnifies with nearest texels (sharp
// pixels). An image larger than GL_MAX_TEXTURE_SIZE is box-filtered down by
// powers of two first; uv coordinates stay 0..1 either way.
// Needs a current context and load_gl(). Alpha is ignored: textures are opaque.
#include <cstdint>
#include <utility>
#include <vector>

#include "gl/texture_pixels.hpp"
#include "lfview/image/image.hpp"

namespace lfgl {

class GlTexture {
 public:
  GlTexture() = default;
  // Keeps the storage of up to spare_sizes earlier sizes when an upload
  // changes the size, so that returning to one of them re-sends only the
  // pixels (glTexSubImage2D). For renderings whose size follows a parameter
  // (SSP's patch size): reallocating cost llvmpipe 15-27 ms per change at
  // thesis size (the fresh pages of 11 MB), re-sending about 1 ms.
  explicit GlTexture(int spare_sizes) : max_spares_(spare_sizes) {}
  ~GlTexture();
  GlTexture(GlTexture&& other) noexcept;
  GlTexture& operator=(GlTexture&& other) noexcept;
  GlTexture(const GlTexture&) = delete;
  GlTexture& operator=(const GlTexture&) = delete;

  // Prepared pixels (prepare_texture, e.g. on a worker thread): only the
  // copy to the GPU happens here.
  void upload(const TexturePixels& pixels);
  void upload(const lf::Image& image);
  void upload(const lf::ImageF& image);
  void reset();

  bool empty() const { return name_ == 0; }
  // The size of the image given (not of the possibly reduced texture).
  int width() const { return width_; }
  int height() const { return height_; }
  // Image pixels per texel: 1 unless the image exceeded the GPU's limit.
  int reduction() const { return reduction_; }
  void* id() const { return reinterpret_cast<void*>(uintptr_t(name_)); }

 private:
  using LevelSizes = std::vector<std::pair<int, int>>;
  struct Storage {
    unsigned name = 0;
    LevelSizes level_sizes;
  };
  void upload_too_large(const TexturePixels& pixels, int limit);
  // Makes the storage for these level sizes current: the current one when it
  // has them, else a spare that has them; true when one was found.
  bool take_storage(const LevelSizes& sizes);
  unsigned name_ = 0;
  int width_ = 0, height_ = 0, reduction_ = 1;
  LevelSizes level_sizes_;       // of the levels uploaded, for glTexSubImage2D
  std::vector<Storage> spares_;  // most recently used last
  int max_spares_ = 0;
};

// GL_MAX_TEXTURE_SIZE of the current context.
int max_texture_size();

// Reads the bound framebuffer (width x height from the bottom-left) into a
// top-down 8-bit RGB image: GL rows are bottom-up, images are top-down.
lf::Image read_framebuffer(int width, int height);

}  // namespace lfgl
