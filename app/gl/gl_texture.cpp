#include "gl/gl_texture.hpp"

#include <algorithm>
#include <stdexcept>
#include <utility>

#include "gl/gl_api.hpp"

namespace lfgl {

int max_texture_size() {
  GLint n = 0;
  glGetIntegerv(GL_MAX_TEXTURE_SIZE, &n);
  return n;
}

GlTexture::~GlTexture() {
  reset();
}

GlTexture::GlTexture(GlTexture&& o) noexcept {
  *this = std::move(o);
}

GlTexture& GlTexture::operator=(GlTexture&& o) noexcept {
  if (this != &o) {
    reset();
    std::swap(name_, o.name_);
    width_ = o.width_;
    height_ = o.height_;
    reduction_ = o.reduction_;
    level_sizes_ = std::move(o.level_sizes_);
    std::swap(spares_, o.spares_);
    max_spares_ = o.max_spares_;
  }
  return *this;
}

void GlTexture::reset() {
  if (name_) glDeleteTextures(1, &name_);
  for (const Storage& s : spares_) glDeleteTextures(1, &s.name);
  spares_.clear();
  name_ = 0;
  width_ = height_ = 0;
  reduction_ = 1;
  level_sizes_.clear();
}

bool GlTexture::take_storage(const LevelSizes& sizes) {
  if (name_ && level_sizes_ == sizes) return true;
  const auto spare = std::find_if(spares_.begin(), spares_.end(),
                                  [&](const Storage& s) { return s.level_sizes == sizes; });
  Storage found;
  if (spare != spares_.end()) {
    found = std::move(*spare);
    spares_.erase(spare);
  }
  if (name_) {
    if (max_spares_ > 0) {
      spares_.push_back({name_, std::move(level_sizes_)});
    } else {
      glDeleteTextures(1, &name_);
    }
  }
  while (int(spares_.size()) > max_spares_) {
    glDeleteTextures(1, &spares_.front().name);
    spares_.erase(spares_.begin());
  }
  name_ = found.name;
  level_sizes_ = std::move(found.level_sizes);
  return name_ != 0;
}

void GlTexture::upload(const TexturePixels& t) {
  if (t.empty()) throw std::runtime_error("cannot upload an empty texture");
  const int limit = max_texture_size();
  if (t.levels[0].width > limit || t.levels[0].height > limit) return upload_too_large(t, limit);
  // A texture kept from an earlier upload, when its levels have these sizes,
  // is updated in place (glTexSubImage2D: no reallocation).
  LevelSizes sizes;
  for (const TextureLevel& l : t.levels) sizes.push_back({l.width, l.height});
  const bool same = take_storage(sizes);
  if (!name_) glGenTextures(1, &name_);
  glBindTexture(GL_TEXTURE_2D, name_);
  glPixelStorei(GL_UNPACK_ROW_LENGTH, 0);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
  for (size_t i = 0; i < t.levels.size(); ++i) {
    const TextureLevel& l = t.levels[i];
    if (same)
      extra.TexSubImage2D(GL_TEXTURE_2D, int(i), 0, 0, l.width, l.height, GL_RGBA, GL_UNSIGNED_BYTE,
                          l.rgba.data());
    else
      glTexImage2D(GL_TEXTURE_2D, int(i), GL_RGBA8, l.width, l.height, 0, GL_RGBA, GL_UNSIGNED_BYTE,
                   l.rgba.data());
  }
  level_sizes_ = std::move(sizes);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAX_LEVEL, int(t.levels.size()) - 1);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_LINEAR);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
  width_ = t.width;
  height_ = t.height;
  reduction_ = t.reduction;
}

void GlTexture::upload_too_large(const TexturePixels& t, int limit) {
  // Rare (a GPU below 16384): skip the levels that exceed the limit.
  TexturePixels fitting;
  fitting.width = t.width;
  fitting.height = t.height;
  fitting.reduction = t.reduction;
  for (const TextureLevel& l : t.levels)
    if (l.width <= limit && l.height <= limit) {
      if (fitting.levels.empty())
        fitting.reduction = t.reduction * (t.levels[0].width / std::max(1, l.width));
      fitting.levels.push_back(l);
    }
  upload(fitting);
}

void GlTexture::upload(const lf::Image& image) {
  upload(prepare_texture(image, max_texture_size()));
}
void GlTexture::upload(const lf::ImageF& image) {
  upload(prepare_texture(image, max_texture_size()));
}

lf::Image read_framebuffer(int width, int height) {
  std::vector<uint8_t> rgba(size_t(width) * height * 4);
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glReadPixels(0, 0, width, height, GL_RGBA, GL_UNSIGNED_BYTE, rgba.data());
  lf::Image out(width, height, 3, 8);
  for (int y = 0; y < height; ++y) {
    const uint8_t* src = &rgba[size_t(height - 1 - y) * width * 4];
    uint8_t* dst = out.data8() + size_t(y) * width * 3;
    for (int x = 0; x < width; ++x)
      for (int c = 0; c < 3; ++c) dst[x * 3 + c] = src[x * 4 + c];
  }
  return out;
}

}  // namespace lfgl
