#include "lfview/image/image_io.hpp"

#include <spng.h>
#include <stb/stb_image.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <memory>
#include <vector>

#include "lfview/util/atomic_file.hpp"
#include "lfview/util/error.hpp"

namespace lf {
namespace {

std::vector<unsigned char> read_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError("cannot open '" + path + "': " + std::strerror(errno));
  std::vector<unsigned char> bytes((std::istreambuf_iterator<char>(in)), {});
  if (bytes.empty())
    throw InputError("'" + path + "' is empty: expected a PNG, JPEG, BMP or TGA image");
  return bytes;
}

bool is_jpeg(const std::vector<unsigned char>& b) {
  return b.size() > 3 && b[0] == 0xFF && b[1] == 0xD8;
}
bool is_png(const std::vector<unsigned char>& b) {
  return b.size() > 8 && b[0] == 0x89 && b[1] == 'P';
}

// stb_image decodes a truncated JPEG without complaint (it pads the missing
// scan with grey); a complete JPEG ends with the EOI marker FF D9.
bool jpeg_is_complete(const std::vector<unsigned char>& b) {
  size_t end = b.size();
  while (end > 2 && b[end - 1] == 0) --end;  // tolerate zero padding
  return end >= 4 && b[end - 2] == 0xFF && b[end - 1] == 0xD9;
}

// PNGs are decoded by libspng straight into the image's own buffer: it
// checks chunk CRCs and truncation (stb_image does not) and keeps 16-bit
// samples in host byte order.
Image decode_png(const std::string& path, const std::vector<unsigned char>& b,
                 const LoadOptions& options) {
  std::unique_ptr<spng_ctx, void (*)(spng_ctx*)> ctx(spng_ctx_new(0), spng_ctx_free);
  spng_set_crc_action(ctx.get(), SPNG_CRC_ERROR, SPNG_CRC_ERROR);
  spng_set_png_buffer(ctx.get(), b.data(), b.size());
  auto fail = [&](int err) {
    return InputError("'" + path + "' is not a valid PNG (" + spng_strerror(err) + ")");
  };
  spng_ihdr ihdr{};
  if (int err = spng_get_ihdr(ctx.get(), &ihdr)) throw fail(err);
  if (uint64_t(ihdr.width) * ihdr.height > options.max_pixels)
    throw InputError("'" + path + "' has " + std::to_string(ihdr.width) + "x" +
                     std::to_string(ihdr.height) + " pixels, more than the limit of " +
                     std::to_string(options.max_pixels) + " (--max-pixels)");
  // Palette images expand to RGB(A); gray below 8 bits to 8-bit gray.
  spng_trns trns{};
  const bool has_trns = spng_get_trns(ctx.get(), &trns) == 0;
  int channels = 0, fmt = SPNG_FMT_PNG;
  switch (ihdr.color_type) {
    case SPNG_COLOR_TYPE_GRAYSCALE:
      channels = 1;
      if (ihdr.bit_depth < 8) fmt = SPNG_FMT_G8;
      break;
    case SPNG_COLOR_TYPE_GRAYSCALE_ALPHA:
      channels = 2;
      break;
    case SPNG_COLOR_TYPE_TRUECOLOR:
      channels = 3;
      break;
    case SPNG_COLOR_TYPE_TRUECOLOR_ALPHA:
      channels = 4;
      break;
    case SPNG_COLOR_TYPE_INDEXED:
      channels = has_trns ? 4 : 3;
      fmt = has_trns ? SPNG_FMT_RGBA8 : SPNG_FMT_RGB8;
      break;
    default:
      throw fail(SPNG_ECOLOR_TYPE);
  }
  const int bits = ihdr.bit_depth == 16 ? 16 : 8;
  Image image(int(ihdr.width), int(ihdr.height), channels, bits);
  size_t size = 0;
  if (int err = spng_decoded_image_size(ctx.get(), fmt, &size)) throw fail(err);
  if (size != image.byte_size()) throw fail(SPNG_EINTERNAL);
  void* dst = bits == 16 ? static_cast<void*>(image.data16()) : static_cast<void*>(image.data8());
  if (int err = spng_decode_image(ctx.get(), dst, size, fmt, 0)) throw fail(err);
  return image;
}

}  // namespace

Image load_image(const std::string& path, const LoadOptions& options) {
  return decode_image(read_file(path), path, options);
}

Image decode_image(const std::vector<unsigned char>& bytes, const std::string& path,
                   const LoadOptions& options) {
  if (bytes.empty())
    throw InputError("'" + path + "' is empty: expected a PNG, JPEG, BMP or TGA image");
  if (is_png(bytes)) return decode_png(path, bytes, options);
  int w = 0, h = 0, n = 0;
  if (!stbi_info_from_memory(bytes.data(), int(bytes.size()), &w, &h, &n))
    throw InputError("'" + path + "' is not a readable image (" + stbi_failure_reason() +
                     "): expected PNG, JPEG, BMP or TGA");
  if (uint64_t(w) * uint64_t(h) > options.max_pixels)
    throw InputError("'" + path + "' has " + std::to_string(w) + "x" + std::to_string(h) +
                     " pixels, more than the limit of " + std::to_string(options.max_pixels) +
                     " (--max-pixels)");
  if (n < 1 || n > 4)
    throw InputError("'" + path + "' has " + std::to_string(n) + " channels; 1 to 4 are supported");
  if (is_jpeg(bytes) && !jpeg_is_complete(bytes))
    throw InputError("'" + path + "' is a truncated JPEG (no end-of-image marker)");

  const bool sixteen = stbi_is_16_bit_from_memory(bytes.data(), int(bytes.size()));
  Image image(w, h, n, sixteen ? 16 : 8);
  void* pixels = sixteen ? static_cast<void*>(stbi_load_16_from_memory(
                               bytes.data(), int(bytes.size()), &w, &h, &n, 0))
                         : static_cast<void*>(stbi_load_from_memory(bytes.data(), int(bytes.size()),
                                                                    &w, &h, &n, 0));
  if (!pixels) throw InputError("'" + path + "' is corrupt (" + stbi_failure_reason() + ")");
  if (sixteen)
    std::memcpy(image.data16(), pixels, image.byte_size());
  else
    std::memcpy(image.data8(), pixels, image.byte_size());
  stbi_image_free(pixels);
  return image;
}

ImageHeader probe_image(const std::string& path) {
  FILE* f = std::fopen(path.c_str(), "rb");
  if (!f) throw InputError("cannot open '" + path + "': " + std::strerror(errno));
  ImageHeader h;
  const int ok = stbi_info_from_file(f, &h.width, &h.height, &h.channels);
  if (ok) {
    std::fseek(f, 0, SEEK_SET);
    h.bits = stbi_is_16_bit_from_file(f) ? 16 : 8;
  }
  std::fclose(f);
  if (!ok)
    throw InputError("'" + path + "' is not a readable image: expected PNG, JPEG, BMP or TGA");
  return h;
}

void save_png(const std::string& path, const Image& image) {
  if (image.empty()) throw InputError("cannot write '" + path + "': the image is empty");
  AtomicFile file(path);
  std::unique_ptr<spng_ctx, void (*)(spng_ctx*)> ctx(spng_ctx_new(SPNG_CTX_ENCODER), spng_ctx_free);
  spng_set_png_file(ctx.get(), file.get());
  static const uint8_t kColorType[5] = {0, SPNG_COLOR_TYPE_GRAYSCALE,
                                        SPNG_COLOR_TYPE_GRAYSCALE_ALPHA, SPNG_COLOR_TYPE_TRUECOLOR,
                                        SPNG_COLOR_TYPE_TRUECOLOR_ALPHA};
  spng_ihdr ihdr{};
  ihdr.width = uint32_t(image.width());
  ihdr.height = uint32_t(image.height());
  ihdr.bit_depth = uint8_t(image.bits());
  ihdr.color_type = kColorType[image.channels()];
  spng_set_ihdr(ctx.get(), &ihdr);
  // SPNG_FMT_PNG takes 16-bit samples in host byte order; spng swaps them.
  const void* data = image.bits() == 16 ? static_cast<const void*>(image.data16())
                                        : static_cast<const void*>(image.data8());
  int err =
      spng_encode_image(ctx.get(), data, image.byte_size(), SPNG_FMT_PNG, SPNG_ENCODE_FINALIZE);
  if (err) throw InputError("cannot encode '" + path + "': " + spng_strerror(err));
  file.commit();
}

void save_text_atomically(const std::string& path, const std::string& text) {
  AtomicFile file(path);
  if (std::fwrite(text.data(), 1, text.size(), file.get()) != text.size())
    throw InputError("cannot write '" + path + "': " + std::strerror(errno));
  file.commit();
}

}  // namespace lf
