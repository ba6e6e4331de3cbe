#include "lfview/image/image.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "image/quantize_samples.hpp"

namespace lf {

Image::Image(int width, int height, int channels, int bits)
    : Image(width, height, channels, bits, 0) {}

Image::Image(int width, int height, int channels, int bits, size_t spare_bytes)
    : width_(width), height_(height), channels_(channels), bits_(bits) {
  if (bits == 16)
    u16_.assign(sample_count() + (spare_bytes + 1) / 2, 0);
  else
    u8_.assign(sample_count() + spare_bytes, 0);
}

Image Image::uninitialized(int width, int height, int channels, int bits, size_t spare_bytes) {
  Image im;
  im.width_ = width, im.height_ = height, im.channels_ = channels, im.bits_ = bits;
  if (bits == 16)
    im.u16_.resize(im.sample_count() + (spare_bytes + 1) / 2);  // default-initialised
  else
    im.u8_.resize(im.sample_count() + spare_bytes);
  return im;
}

double Image::get(int x, int y, int c) const {
  size_t i = (size_t(y) * width_ + x) * channels_ + c;
  return bits_ == 16 ? u16_[i] / 65535.0 : u8_[i] / 255.0;
}

void Image::set(int x, int y, int c, double value) {
  fingerprint_.forget();
  size_t i = (size_t(y) * width_ + x) * channels_ + c;
  double v = std::clamp(std::isfinite(value) ? value : 0.0, 0.0, 1.0) * max_value();
  if (bits_ == 16)
    u16_[i] = uint16_t(std::lround(v));
  else
    u8_[i] = uint8_t(std::lround(v));
}

Image quantize(const ImageF& image, int bits) {
  Image out(image.width, image.height, image.channels, bits);
  if (bits == 16)
    detail::quantize_samples(image.pixels.data(), out.data16(), image.pixels.size());
  else
    detail::quantize_samples(image.pixels.data(), out.data8(), image.pixels.size());
  return out;
}

ImageF to_float(const Image& image) {
  ImageF out(image.width(), image.height(), image.channels());
  const size_t n = image.sample_count();
  if (image.bits() == 16)
    for (size_t i = 0; i < n; ++i) out.pixels[i] = image.data16()[i] * (1.f / 65535.f);
  else
    for (size_t i = 0; i < n; ++i) out.pixels[i] = image.data8()[i] * (1.f / 255.f);
  return out;
}

double max_abs_difference(const ImageF& a, const ImageF& b) {
  if (a.width != b.width || a.height != b.height || a.channels != b.channels)
    return std::numeric_limits<double>::infinity();
  double worst = 0;
  for (size_t i = 0; i < a.pixels.size(); ++i) {
    double d = std::fabs(double(a.pixels[i]) - double(b.pixels[i]));
    if (!(d <= worst)) worst = d;  // NaN propagates: it must fail a comparison
  }
  return worst;
}

}  // namespace lf
