#pragma once
// Images in their native storage (8 or 16 bits per sample, interleaved), and
// float images (normalised to [0, 1]) for rendered output.
#include <atomic>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "lfview/image/huge_page_allocator.hpp"

namespace lf {

// A decoded image kept in 8- or 16-bit samples: a 7104x5328 RGB light field
// is 113 MB as bytes but would be 454 MB as floats.
// Colour channels: every channel but an alpha channel (the 2nd of 2, the 4th of 4).
inline int colour_channels(int channels) {
  return channels == 2 || channels == 4 ? channels - 1 : channels;
}

class Image {
 public:
  Image() = default;
  Image(int width, int height, int channels, int bits);
  // With room for `spare_bytes` more bytes after the samples, for a decoder
  // that works in place (a PNG's filter bytes, one per row).
  Image(int width, int height, int channels, int bits, size_t spare_bytes);
  // Samples left unset, for a writer that sets every one (a renderer, a
  // decoder), with room for `spare_bytes` more as above.
  static Image uninitialized(int width, int height, int channels, int bits, size_t spare_bytes = 0);

  int width() const { return width_; }
  int height() const { return height_; }
  int channels() const { return channels_; }
  int bits() const { return bits_; }  // 8 or 16
  bool empty() const { return width_ == 0 || height_ == 0; }
  size_t sample_count() const { return size_t(width_) * height_ * channels_; }
  size_t byte_size() const { return sample_count() * (bits_ / 8); }
  double max_value() const { return bits_ == 16 ? 65535.0 : 255.0; }

  // The non-const accessors forget the remembered fingerprint (see below):
  // write through a pointer from them before the image is fingerprinted again.
  uint8_t* data8() { return fingerprint_.forget(), u8_.data(); }
  const uint8_t* data8() const { return u8_.data(); }
  uint16_t* data16() { return fingerprint_.forget(), u16_.data(); }
  const uint16_t* data16() const { return u16_.data(); }

  // A content hash remembered by image_fingerprint() (disparity_cache.hpp),
  // so that a light field already loaded is not hashed again; 0 = unknown.
  uint64_t remembered_fingerprint() const { return fingerprint_.value.load(); }
  void remember_fingerprint(uint64_t h) const { fingerprint_.value.store(h); }

  // Slow per-sample access, normalised to [0, 1]; for references and tests.
  double get(int x, int y, int c) const;
  void set(int x, int y, int c, double value);  // clamps and rounds

 private:
  struct Memo {  // copies carry the value (same samples); edits forget it
    mutable std::atomic<uint64_t> value{0};
    Memo() = default;
    Memo(const Memo& o) : value(o.value.load()) {}
    Memo& operator=(const Memo& o) { return value.store(o.value.load()), *this; }
    void forget() { value.store(0); }
  };
  int width_ = 0, height_ = 0, channels_ = 0, bits_ = 8;
  Memo fingerprint_;
  PixelVector<uint8_t> u8_;
  PixelVector<uint16_t> u16_;
};

// A float image, interleaved, values nominally in [0, 1].
struct ImageF {
  int width = 0, height = 0, channels = 0;
  PixelVector<float> pixels;

  ImageF() = default;
  ImageF(int w, int h, int c) : width(w), height(h), channels(c), pixels(size_t(w) * h * c, 0.f) {}
  // Samples left unset, for a renderer that writes every one (in parallel).
  static ImageF uninitialized(int w, int h, int c) {
    ImageF im;
    im.width = w, im.height = h, im.channels = c;
    im.pixels.resize(size_t(w) * h * c);
    return im;
  }
  float& at(int x, int y, int c) { return pixels[(size_t(y) * width + x) * channels + c]; }
  float at(int x, int y, int c) const { return pixels[(size_t(y) * width + x) * channels + c]; }
  bool empty() const { return pixels.empty(); }
};

// Quantise a float image to 8 or 16 bits (round to nearest, clamp to [0, 1]).
Image quantize(const ImageF& image, int bits);
// Normalise a stored image to floats.
ImageF to_float(const Image& image);

// The largest absolute per-sample difference of two float images of one shape
// (infinity if the shapes differ).
double max_abs_difference(const ImageF& a, const ImageF& b);

}  // namespace lf
