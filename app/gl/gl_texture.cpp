#include "gl/gl_texture.hpp"

#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <utility>
#include <vector>

#include "gl/gl_api.hpp"

namespace lfgl {
namespace {

// Sample (x, y, c) of an image as 0..255; grey and grey+alpha become grey RGB.
struct ImageSampler {
  const lf::Image& im;
  int value(int x, int y, int c) const {
    const int ch = im.channels();
    const int k = ch >= 3 ? c : 0;
    const size_t i = (size_t(y) * im.width() + x) * ch + k;
    if (im.bits() == 16) return (im.data16()[i] * 255 + 32767) / 65535;
    return im.data8()[i];
  }
};

struct ImageFSampler {
  const lf::ImageF& im;
  int value(int x, int y, int c) const {
    const int k = im.channels >= 3 ? c : 0;
    return int(std::clamp(im.at(x, y, k), 0.f, 1.f) * 255.f + 0.5f);
  }
};

// Fills one RGBA8 texture row, averaging reduction x reduction image pixels.
template <class Sampler>
void texture_row(const Sampler& s, int width, int height, int reduction, int ty, uint8_t* out) {
  if (reduction == 1) {
    for (int x = 0; x < width; ++x) {
      for (int c = 0; c < 3; ++c) out[x * 4 + c] = uint8_t(s.value(x, ty, c));
      out[x * 4 + 3] = 255;
    }
    return;
  }
  const int tw = (width + reduction - 1) / reduction;
  for (int tx = 0; tx < tw; ++tx) {
    int sum[3] = {0, 0, 0}, n = 0;
    for (int y = ty * reduction; y < std::min(height, (ty + 1) * reduction); ++y)
      for (int x = tx * reduction; x < std::min(width, (tx + 1) * reduction); ++x, ++n)
        for (int c = 0; c < 3; ++c) sum[c] += s.value(x, y, c);
    for (int c = 0; c < 3; ++c) out[tx * 4 + c] = uint8_t((sum[c] + n / 2) / n);
    out[tx * 4 + 3] = 255;
  }
}

}  // namespace

GlTexture::~GlTexture() { reset(); }

GlTexture::GlTexture(GlTexture&& o) noexcept { *this = std::move(o); }

GlTexture& GlTexture::operator=(GlTexture&& o) noexcept {
  if (this != &o) {
    reset();
    std::swap(name_, o.name_);
    width_ = o.width_;
    height_ = o.height_;
    reduction_ = o.reduction_;
  }
  return *this;
}

void GlTexture::reset() {
  if (name_) glDeleteTextures(1, &name_);
  name_ = 0;
  width_ = height_ = 0;
  reduction_ = 1;
}

template <class RowFn>
void GlTexture::upload_rows(int width, int height, RowFn&& row_to_rgba8) {
  if (width < 1 || height < 1) throw std::runtime_error("cannot upload an empty image as a texture");
  GLint max_size = 0;
  glGetIntegerv(GL_MAX_TEXTURE_SIZE, &max_size);
  int reduction = 1;
  while ((width + reduction - 1) / reduction > max_size || (height + reduction - 1) / reduction > max_size)
    reduction *= 2;
  int tw = (width + reduction - 1) / reduction, th = (height + reduction - 1) / reduction;
  // Level 0 converted in parallel rows; the smaller levels are 2x2 box means
  // computed here too: llvmpipe's glGenerateMipmap takes longer than the render.
  std::vector<uint8_t> level(size_t(tw) * th * 4), next;
  tbb::parallel_for(tbb::blocked_range<int>(0, th, 16), [&](const tbb::blocked_range<int>& r) {
    for (int y = r.begin(); y != r.end(); ++y) row_to_rgba8(reduction, y, &level[size_t(y) * tw * 4]);
  });
  if (!name_) glGenTextures(1, &name_);
  glBindTexture(GL_TEXTURE_2D, name_);
  glPixelStorei(GL_UNPACK_ROW_LENGTH, 0);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
  int levels = 0;
  for (;; ++levels) {
    glTexImage2D(GL_TEXTURE_2D, levels, GL_RGBA8, tw, th, 0, GL_RGBA, GL_UNSIGNED_BYTE, level.data());
    if (tw == 1 && th == 1) break;
    const int nw = std::max(1, tw / 2), nh = std::max(1, th / 2);
    next.resize(size_t(nw) * nh * 4);
    tbb::parallel_for(tbb::blocked_range<int>(0, nh, 16), [&](const tbb::blocked_range<int>& r) {
      for (int y = r.begin(); y != r.end(); ++y)
        for (int x = 0; x < nw; ++x)
          for (int c = 0; c < 4; ++c) {
            const int x0 = std::min(2 * x, tw - 1), x1 = std::min(2 * x + 1, tw - 1);
            const int y0 = std::min(2 * y, th - 1), y1 = std::min(2 * y + 1, th - 1);
            const int sum = level[(size_t(y0) * tw + x0) * 4 + c] + level[(size_t(y0) * tw + x1) * 4 + c] +
                            level[(size_t(y1) * tw + x0) * 4 + c] + level[(size_t(y1) * tw + x1) * 4 + c];
            next[(size_t(y) * nw + x) * 4 + c] = uint8_t((sum + 2) / 4);
          }
    });
    level.swap(next);
    tw = nw, th = nh;
  }
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAX_LEVEL, levels);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_LINEAR);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
  width_ = width;
  height_ = height;
  reduction_ = reduction;
}

void GlTexture::upload(const lf::Image& image) {
  const ImageSampler s{image};
  upload_rows(image.width(), image.height(), [&](int reduction, int ty, uint8_t* out) {
    texture_row(s, image.width(), image.height(), reduction, ty, out);
  });
}

void GlTexture::upload(const lf::ImageF& image) {
  const ImageFSampler s{image};
  upload_rows(image.width, image.height, [&](int reduction, int ty, uint8_t* out) {
    texture_row(s, image.width, image.height, reduction, ty, out);
  });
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
