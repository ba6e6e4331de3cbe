#pragma once
// Reading and writing images. Errors throw lf::InputError with the path.
#include <cstdint>
#include <string>
#include <vector>

#include "lfview/image/image.hpp"

namespace lf {

struct LoadOptions {
  // Images with more pixels are refused before any pixel memory is allocated.
  uint64_t max_pixels = uint64_t(1) << 28;
};

// Loads PNG (8 and 16 bit), JPEG, BMP or TGA with 1 to 4 channels, keeping the
// native bit depth. A missing, truncated or corrupt file is an InputError.
Image load_image(const std::string& path, const LoadOptions& options = {});
// The same from the file's bytes (`path` names it in messages): the fuzz target's entry point.
Image decode_image(const std::vector<unsigned char>& bytes, const std::string& path,
                   const LoadOptions& options = {});

// Size, channels and bit depth from the file's header, without decoding it.
struct ImageHeader {
  int width = 0, height = 0, channels = 0, bits = 8;
};
ImageHeader probe_image(const std::string& path);

// Writes an 8- or 16-bit PNG atomically: a temporary file in the same folder
// is renamed over the target, so a failure never leaves a partial file.
void save_png(const std::string& path, const Image& image);

// Writes any small text file atomically (sidecars, CSV maps).
void save_text_atomically(const std::string& path, const std::string& text);

}  // namespace lf
