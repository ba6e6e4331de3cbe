#include "lfview/study/display_image.hpp"

#include <stb/stb_image_resize.h>

#include <algorithm>
#include <cmath>

#include "lfview/util/error.hpp"

namespace lf {

Image to_rgba8(const Image& src) {
  Image out(src.width(), src.height(), 4, 8);
  uint8_t* o = out.data8();
  const int n = src.channels();
  const size_t pixels = size_t(src.width()) * src.height();
  for (size_t i = 0; i < pixels; ++i) {
    uint8_t v[4] = {0, 0, 0, 255};
    for (int c = 0; c < n; ++c)
      v[c] = src.bits() == 16 ? uint8_t((src.data16()[i * n + c] * 255u + 32767u) / 65535u)
                              : src.data8()[i * n + c];
    if (n <= 2) {  // gray (+ alpha)
      v[3] = n == 2 ? v[1] : 255;
      v[1] = v[2] = v[0];
    }
    std::copy(v, v + 4, o + i * 4);
  }
  return out;
}

Image resize_rgba8(const Image& src, int width, int height) {
  if (src.channels() != 4 || src.bits() != 8)
    throw InputError("resize_rgba8: expected an 8-bit RGBA image");
  if (width < 1 || height < 1) throw InputError("resize_rgba8: empty target size");
  Image out(width, height, 4, 8);
  if (width == src.width() && height == src.height()) {
    std::copy(src.data8(), src.data8() + src.byte_size(), out.data8());
    return out;
  }
  if (!stbir_resize_uint8_srgb(src.data8(), src.width(), src.height(), 0, out.data8(), width,
                               height, 0, 4, 3, 0))
    throw InputError("cannot resize an image to " + std::to_string(width) + "x" +
                     std::to_string(height));
  return out;
}

PairLayout layout_pair(int screen_w, int screen_h, int max_height, int panel_height, int margin,
                       int lw, int lh, int rw, int rh, int gap) {
  const int half = std::max(1, (screen_w - std::max(0, gap)) / 2);
  // Horizontally an image may fill its half: the thesis's 4:3 images at 720 px
  // are 960 px wide, exactly half of a 1920 px screen.
  const int avail_w = std::max(1, half);
  const int avail_h = std::max(1, screen_h - panel_height - 2 * margin);
  // The tallest common height at which both images fit their half.
  const int fit_l = int(std::floor(double(avail_w) * lh / lw));
  const int fit_r = int(std::floor(double(avail_w) * rh / rw));
  PairLayout L;
  L.height = std::max(1, std::min({max_height, avail_h, fit_l, fit_r}));
  auto width_at = [&](int w, int h) {
    return std::max(1, int(std::lround(double(L.height) * w / h)));
  };
  const int y = std::max(0, (screen_h - panel_height - L.height) / 2);
  L.left = {0, y, std::min(width_at(lw, lh), avail_w), L.height};
  L.right = {0, y, std::min(width_at(rw, rh), avail_w), L.height};
  L.left.x = (half - L.left.width) / 2;
  L.right.x = screen_w - half + (half - L.right.width) / 2;
  return L;
}

}  // namespace lf
