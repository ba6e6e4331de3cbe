#include "gl/texture_pixels.hpp"

#include <tbb/parallel_for.h>

#include <algorithm>
#include <cstring>
#include <stdexcept>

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

// Texel x of the next level from two texels of each of rows a and b:
// (a0 + a1 + b0 + b1 + 2) / 4 per byte. The two texels are one 64-bit word;
// its even and odd bytes are summed in 16-bit lanes, so all four channels go
// at once (exact: a lane holds at most 4 * 255 + 2).
inline uint32_t box_of_texel_pairs(const uint8_t* a, const uint8_t* b) {
  constexpr uint64_t kLanes = 0x00FF00FF00FF00FFull;
  uint64_t p, q;
  std::memcpy(&p, a, 8);
  std::memcpy(&q, b, 8);
  uint64_t even = (p & kLanes) + (q & kLanes), odd = ((p >> 8) & kLanes) + ((q >> 8) & kLanes);
  even += even >> 32;  // texel 0's lanes plus texel 1's, in the low half
  odd += odd >> 32;
  const uint32_t e = uint32_t((even + 0x00020002u) >> 2) & 0x00FF00FFu;
  const uint32_t o = uint32_t((odd + 0x00020002u) >> 2) & 0x00FF00FFu;
  return e | (o << 8);
}

// The next mipmap level: 2x2 box means (an odd last row/column repeats).
// Level sizes halve rounding down, so texel x reads columns 2x and 2x + 1,
// both inside the level above unless it is one texel wide (then repeated).
TextureLevel half_level(const TextureLevel& l) {
  TextureLevel n{std::max(1, l.width / 2), std::max(1, l.height / 2), {}};
  n.rgba.resize(size_t(n.width) * n.height * 4);
  const size_t row = size_t(l.width) * 4;
  tbb::parallel_for(
      tbb::blocked_range<int>(0, n.height, 16), [&](const tbb::blocked_range<int>& r) {
        for (int y = r.begin(); y != r.end(); ++y) {
          const uint8_t* a = l.rgba.data() + size_t(2 * y) * row;
          const uint8_t* b = a + (2 * y + 1 < l.height ? row : 0);
          uint8_t* out = n.rgba.data() + size_t(y) * n.width * 4;
          if (l.width == 1) {  // one column: it is both texels
            for (int c = 0; c < 4; ++c) out[c] = uint8_t((2 * a[c] + 2 * b[c] + 2) / 4);
            continue;
          }
          for (int x = 0; x < n.width; ++x) {
            const uint32_t t = box_of_texel_pairs(a + size_t(x) * 8, b + size_t(x) * 8);
            std::memcpy(out + size_t(x) * 4, &t, 4);
          }
        }
      });
  return n;
}

void add_mipmaps(TexturePixels& t) {
  while (t.levels.back().width > 1 || t.levels.back().height > 1)
    t.levels.push_back(half_level(t.levels.back()));
}

template <class Sampler>
TexturePixels prepare(const Sampler& s, int width, int height, int max_size) {
  if (width < 1 || height < 1) throw std::runtime_error("cannot make a texture of an empty image");
  TexturePixels t;
  t.width = width;
  t.height = height;
  while ((width + t.reduction - 1) / t.reduction > max_size ||
         (height + t.reduction - 1) / t.reduction > max_size)
    t.reduction *= 2;
  TextureLevel l0{
      (width + t.reduction - 1) / t.reduction, (height + t.reduction - 1) / t.reduction, {}};
  l0.rgba.resize(size_t(l0.width) * l0.height * 4);
  tbb::parallel_for(
      tbb::blocked_range<int>(0, l0.height, 16), [&](const tbb::blocked_range<int>& r) {
        for (int y = r.begin(); y != r.end(); ++y)
          texture_row(s, width, height, t.reduction, y, &l0.rgba[size_t(y) * l0.width * 4]);
      });
  t.levels.push_back(std::move(l0));
  add_mipmaps(t);
  return t;
}

}  // namespace

TexturePixels prepare_texture(const lf::Image& image, int max_size) {
  return prepare(ImageSampler{image}, image.width(), image.height(), max_size);
}

TexturePixels prepare_texture(const lf::ImageF& image, int max_size) {
  return prepare(ImageFSampler{image}, image.width, image.height, max_size);
}

TexturePixels render_texture(const lf::LightField& lf, const lf::RenderSettings& settings,
                             int max_size) {
  const lf::RenderSize size = lf::render_size(lf, settings);
  if (size.width > max_size || size.height > max_size)
    return prepare_texture(lf::render(lf, settings), max_size);
  TexturePixels t;
  t.width = size.width;
  t.height = size.height;
  t.rendered = true;
  TextureLevel l0{size.width, size.height, {}};
  l0.rgba.resize(size_t(size.width) * size.height * 4);  // no zero-fill: the renderer writes all
  lf::render_into(lf, settings,
                  lf::rgba8_target(l0.rgba.data(), size.width, size.height, lf.image.channels(),
                                   size_t(size.width) * 4));
  t.levels.push_back(std::move(l0));
  add_mipmaps(t);
  return t;
}

}  // namespace lfgl
