#pragma once
// Reading and writing images. Errors throw lf::InputError with the path.
//
// Read: PNG, JPEG, TIFF, BMP and TGA, chosen by the file's magic bytes (TGA,
// which has none, by a ".tga" name), from regular files only. Written: PNG
// (.png, or "-" for standard output) and TIFF (.tif, .tiff).
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "lfview/image/image.hpp"

namespace lf {

struct LoadOptions {
  // Images with more pixels are refused before any pixel memory is allocated.
  uint64_t max_pixels = uint64_t(1) << 28;
};

// Loads an image with 1 to 4 channels, keeping its bit depth (8 or 16). A
// missing, truncated or corrupt file, a format lfview does not read, or a
// FIFO, device or directory is an InputError.
Image load_image(const std::string& path, const LoadOptions& options = {});
// Decodes an image file held in memory (the image fuzz target's entry point).
// `name` appears in messages; ending in ".tga" it lets a TGA be read.
Image decode_image(const uint8_t* bytes, size_t size, const LoadOptions& options = {},
                   const std::string& name = "(memory)");

// Size, channels and bit depth from the file's header: reads only as much of
// the file as the header takes.
struct ImageHeader {
  int width = 0, height = 0, channels = 0, bits = 8;
};
ImageHeader probe_image(const std::string& path);

// libdeflate's level for PNG (and TIFF) output: 0 stores, 1 is fastest, 12
// smallest. The default favours speed (see docs/image-formats.md).
constexpr int kDefaultPngLevel = 1;
struct SaveOptions {
  int png_level = kDefaultPngLevel;
};

// Writes an 8- or 16-bit image in the format its name's extension chooses
// (.png, .tif, .tiff; "-" writes a PNG to standard output), atomically: a
// temporary file in the same folder is renamed over the target, so a failure
// never leaves a partial file. Another extension is an InputError.
void save_image(const std::string& path, const Image& image, const SaveOptions& options = {});
// The same check of the name alone, for commands to run before their work.
void check_output_name(const std::string& path);

// Writes a PNG whatever the name (atomically, as save_image).
void save_png(const std::string& path, const Image& image, const SaveOptions& options = {});

// Writes any small text file atomically (sidecars, CSV maps).
void save_text_atomically(const std::string& path, const std::string& text);

}  // namespace lf
