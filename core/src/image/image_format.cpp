// Which decoder reads a file: decided by its magic bytes, never by its name
// (except TGA, which has no magic bytes).
#include <algorithm>
#include <cstring>

#include "image/codecs.hpp"
#include "lfview/util/error.hpp"

namespace lf::detail {
namespace {

bool starts_with(const ImageBytes& b, const char* magic, size_t n) {
  return b.size >= n && std::memcmp(b.data, magic, n) == 0;
}

bool is_pnm(const ImageBytes& b) {
  return b.size >= 3 && b.data[0] == 'P' && b.data[1] >= '1' && b.data[1] <= '7' &&
         (b.data[2] == ' ' || b.data[2] == '\n' || b.data[2] == '\r' || b.data[2] == '\t');
}

// Formats lfview recognises only to refuse them by name.
const char* refused_format(const ImageBytes& b) {
  if (starts_with(b, "GIF87a", 6) || starts_with(b, "GIF89a", 6)) return "GIF";
  if (starts_with(b, "8BPS", 4)) return "PSD (Photoshop)";
  if (starts_with(b, "#?RADIANCE", 10) || starts_with(b, "#?RGBE", 6)) return "HDR (Radiance)";
  if (is_pnm(b)) return "PNM (netpbm)";
  if (starts_with(b, "RIFF", 4) && b.size >= 12 && std::memcmp(b.data + 8, "WEBP", 4) == 0)
    return "WebP";
  if (starts_with(b, "\x76\x2f\x31\x01", 4)) return "OpenEXR";
  if (starts_with(b, "\0\0\0\x0cjP  ", 8) || starts_with(b, "\xff\x4f\xff\x51", 4))
    return "JPEG 2000";
  if (starts_with(b, "qoif", 4)) return "QOI";
  if (b.size >= 12 && std::memcmp(b.data + 4, "ftyp", 4) == 0) return "HEIF/AVIF";
  return nullptr;
}

bool has_tga_name(const std::string& name) {
  if (name.size() < 4) return false;
  std::string ext = name.substr(name.size() - 4);
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return std::tolower(c); });
  return ext == ".tga";
}

constexpr const char* kValid = "PNG, JPEG, TIFF, BMP or TGA";

}  // namespace

const char* format_name(ImageFormat format) {
  switch (format) {
    case ImageFormat::png:
      return "PNG";
    case ImageFormat::jpeg:
      return "JPEG";
    case ImageFormat::bmp:
      return "BMP";
    case ImageFormat::tga:
      return "TGA";
    case ImageFormat::tiff:
      return "TIFF";
  }
  return "?";
}

void fail(const ImageBytes& bytes, const std::string& what) {
  throw InputError("'" + bytes.name + "' " + what);
}

void check_not_empty(const ImageBytes& bytes, uint64_t width, uint64_t height) {
  if (width == 0 || height == 0)
    fail(bytes, "claims " + std::to_string(width) + "x" + std::to_string(height) +
                    " pixels: an image needs at least one pixel");
}

void check_pixel_limit(const ImageBytes& bytes, uint64_t width, uint64_t height,
                       const LoadOptions& options) {
  check_not_empty(bytes, width, height);
  if (width > uint64_t(INT32_MAX) || height > uint64_t(INT32_MAX) ||
      width * height > options.max_pixels)
    fail(bytes, "has " + std::to_string(width) + "x" + std::to_string(height) +
                    " pixels, more than the limit of " + std::to_string(options.max_pixels) +
                    " (--max-pixels)");
}

ImageFormat detect_format(const ImageBytes& b) {
  if (b.file_size == 0) fail(b, std::string("is empty: expected a ") + kValid + " image");
  if (starts_with(b, "\x89PNG\r\n\x1a\n", 8)) return ImageFormat::png;
  if (starts_with(b, "\xff\xd8\xff", 3)) return ImageFormat::jpeg;
  if (starts_with(b, "II*\0", 4) || starts_with(b, "MM\0*", 4) || starts_with(b, "II+\0", 4) ||
      starts_with(b, "MM\0+", 4))
    return ImageFormat::tiff;
  if (starts_with(b, "BM", 2)) return ImageFormat::bmp;
  if (const char* other = refused_format(b))
    fail(b, std::string("is a ") + other + " image; lfview reads " + kValid);
  if (has_tga_name(b.name)) return ImageFormat::tga;
  fail(b, std::string("is not an image lfview reads (unknown format): expected ") + kValid);
}

}  // namespace lf::detail
