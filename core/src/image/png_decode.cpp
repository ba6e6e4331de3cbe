// PNG decoding. libspng parses every PNG (and decodes the variants the fast
// path leaves to it); the fast path gathers the IDAT stream, inflates it with
// libdeflate in one call (several times zlib's speed) straight into the
// image's buffer, and unfilters it there.
#include <libdeflate.h>
#include <spng.h>

#include <cstring>
#include <memory>
#include <vector>

#include "image/codecs.hpp"
#include "image/png_paeth.hpp"

namespace lf::detail {
namespace {

using SpngContext = std::unique_ptr<spng_ctx, void (*)(spng_ctx*)>;

[[noreturn]] void fail_spng(const ImageBytes& b, int err) {
  fail(b, std::string("is not a valid PNG (") + spng_strerror(err) + ")");
}

SpngContext open_spng(const ImageBytes& b) {
  SpngContext ctx(spng_ctx_new(0), spng_ctx_free);
  if (!ctx) throw std::bad_alloc();
  spng_set_crc_action(ctx.get(), SPNG_CRC_ERROR, SPNG_CRC_ERROR);
  spng_set_png_buffer(ctx.get(), b.data, b.size);
  return ctx;
}

// The channels libspng produces, and the format to ask for: palette images
// expand to RGB(A), gray below 8 bits to 8-bit gray.
struct PngLayout {
  spng_ihdr ihdr{};
  int channels = 0, bits = 8, fmt = SPNG_FMT_PNG;
};

PngLayout read_layout(spng_ctx* ctx, const ImageBytes& b) {
  PngLayout l;
  if (int err = spng_get_ihdr(ctx, &l.ihdr)) fail_spng(b, err);
  spng_trns trns{};
  const bool has_trns = spng_get_trns(ctx, &trns) == 0;
  switch (l.ihdr.color_type) {
    case SPNG_COLOR_TYPE_GRAYSCALE:
      l.channels = 1;
      if (l.ihdr.bit_depth < 8) l.fmt = SPNG_FMT_G8;
      break;
    case SPNG_COLOR_TYPE_GRAYSCALE_ALPHA:
      l.channels = 2;
      break;
    case SPNG_COLOR_TYPE_TRUECOLOR:
      l.channels = 3;
      break;
    case SPNG_COLOR_TYPE_TRUECOLOR_ALPHA:
      l.channels = 4;
      break;
    case SPNG_COLOR_TYPE_INDEXED:
      l.channels = has_trns ? 4 : 3;
      l.fmt = has_trns ? SPNG_FMT_RGBA8 : SPNG_FMT_RGB8;
      break;
    default:
      fail_spng(b, SPNG_ECOLOR_TYPE);
  }
  l.bits = l.ihdr.bit_depth == 16 ? 16 : 8;
  return l;
}

uint32_t be32(const uint8_t* p) {
  return uint32_t(p[0]) << 24 | uint32_t(p[1]) << 16 | uint32_t(p[2]) << 8 | p[3];
}

// One row: filtered bytes `in` and the previous unfiltered row `prev` (zeros
// for the first) to unfiltered bytes `out`. bpp: bytes per pixel.
bool unfilter_row(int filter, const uint8_t* __restrict in, const uint8_t* __restrict prev,
                  uint8_t* __restrict out, size_t n, size_t bpp) {
  switch (filter) {
    case 0:
      std::memcpy(out, in, n);
      return true;
    case 1:
      for (size_t i = 0; i < bpp; ++i) out[i] = in[i];
      for (size_t i = bpp; i < n; ++i) out[i] = uint8_t(in[i] + out[i - bpp]);
      return true;
    case 2:
      for (size_t i = 0; i < n; ++i) out[i] = uint8_t(in[i] + prev[i]);
      return true;
    case 3:
      for (size_t i = 0; i < bpp; ++i) out[i] = uint8_t(in[i] + (prev[i] >> 1));
      for (size_t i = bpp; i < n; ++i) out[i] = uint8_t(in[i] + ((out[i - bpp] + prev[i]) >> 1));
      return true;
    case 4:
      for (size_t i = 0; i < bpp; ++i) out[i] = uint8_t(in[i] + prev[i]);  // paeth(0, b, 0) = b
      for (size_t i = bpp; i < n; ++i)
        out[i] = uint8_t(in[i] + paeth(out[i - bpp], prev[i], prev[i - bpp]));
      return true;
    default:
      return false;
  }
}

// Every chunk's length and CRC, the IDAT chunks' order and the final IEND
// are checked for every PNG (libspng stops reading at the end of the image
// data, so a file cut in its last chunks would pass it); the IDAT payloads'
// places are kept for the fast path.
struct Piece {
  size_t offset, size;
};

std::vector<Piece> scan_chunks(const ImageBytes& b) {
  std::vector<Piece> pieces;
  bool idat_ended = false, iend = false;
  size_t pos = 8;
  while (!iend) {
    if (b.size - pos < 12) fail(b, "is a truncated PNG (it ends before its IEND chunk)");
    const uint32_t length = be32(b.data + pos);
    if (length > 0x7fffffffu) fail(b, "is not a valid PNG (a chunk length over 2^31)");
    if (b.size - pos - 12 < length) fail(b, "is a truncated PNG (its last chunk is cut short)");
    const uint8_t* type = b.data + pos + 4;
    if (libdeflate_crc32(0, type, length + 4) != be32(type + 4 + length))
      fail(b, "is not a valid PNG (CRC error in a " +
                  std::string(reinterpret_cast<const char*>(type), 4) + " chunk)");
    const bool idat = std::memcmp(type, "IDAT", 4) == 0;
    if (idat && idat_ended) fail(b, "is not a valid PNG (IDAT chunks are not consecutive)");
    if (idat) pieces.push_back({pos + 8, length});
    if (!idat && !pieces.empty()) idat_ended = true;
    iend = std::memcmp(type, "IEND", 4) == 0;
    pos += 12 + size_t(length);
  }
  if (pieces.empty()) fail(b, "is not a valid PNG (no IDAT chunk)");
  return pieces;
}

// The IDAT stream in one piece: a single IDAT where it lies; several moved
// together inside `scratch` (each towards the front, never over a chunk not
// yet moved), or else copied.
struct IdatStream {
  const uint8_t* data = nullptr;
  size_t size = 0;
  std::vector<uint8_t> copy;
  bool moved = false;  // inside scratch: libspng can no longer read the file
};

IdatStream gather_idat(const ImageBytes& b, const std::vector<Piece>& pieces, uint8_t* scratch) {
  IdatStream out;
  if (pieces.size() == 1) {
    out.data = b.data + pieces[0].offset;
    out.size = pieces[0].size;
    return out;
  }
  size_t total = 0;
  for (const Piece& p : pieces) total += p.size;
  uint8_t* dst = nullptr;
  if (scratch) {
    dst = scratch + pieces[0].offset;
    out.moved = true;
  } else {
    out.copy.resize(total);
    dst = out.copy.data();
  }
  size_t at = 0;
  for (const Piece& p : pieces) {
    std::memmove(dst + at, b.data + p.offset, p.size);
    at += p.size;
  }
  out.data = dst;
  out.size = total;
  return out;
}

bool fast_path_applies(const PngLayout& l) {
  return l.ihdr.interlace_method == 0 && (l.ihdr.bit_depth == 8 || l.ihdr.bit_depth == 16) &&
         l.ihdr.color_type != SPNG_COLOR_TYPE_INDEXED;
}

// Inflates into the image's own buffer (which has one spare byte per row for
// the filter bytes), then unfilters row by row towards the front of it: row
// y's output ends before row y+1's input begins. 16-bit samples are swapped
// to host order as each row is written.
// `moved` tells whether IDAT data was moved inside `scratch` (after every
// check of the chunks has passed), so that libspng can no longer read it.
bool decode_fast(const ImageBytes& b, const PngLayout& l, const std::vector<Piece>& pieces,
                 uint8_t* scratch, Image& image, bool& moved) {
  const IdatStream idat = gather_idat(b, pieces, scratch);
  moved = idat.moved;
  const size_t w = l.ihdr.width, h = l.ihdr.height, bytes = size_t(l.bits / 8);
  const size_t bpp = size_t(l.channels) * bytes, row = w * bpp, filtered = h * (row + 1);
  image = Image::uninitialized(int(w), int(h), l.channels, l.bits, h);  // inflate writes it all
  uint8_t* buf = l.bits == 16 ? reinterpret_cast<uint8_t*>(image.data16()) : image.data8();
  std::unique_ptr<libdeflate_decompressor, void (*)(libdeflate_decompressor*)> d(
      libdeflate_alloc_decompressor(), libdeflate_free_decompressor);
  if (!d) throw std::bad_alloc();
  size_t in_used = 0;
  if (libdeflate_zlib_decompress_ex(d.get(), idat.data, idat.size, buf, filtered, &in_used,
                                    nullptr) != LIBDEFLATE_SUCCESS)
    return false;
  std::vector<uint8_t> rows(2 * row);
  uint8_t *prev = rows.data(), *cur = rows.data() + row;
  std::memset(prev, 0, row);
  for (size_t y = 0; y < h; ++y) {
    const uint8_t* in = buf + y * (row + 1);
    if (!unfilter_row(in[0], in + 1, prev, cur, row, bpp)) return false;
    uint8_t* out = buf + y * row;
    if (bytes == 1) {
      std::memcpy(out, cur, row);
    } else {
      for (size_t i = 0; i < row; i += 2) {
        out[i] = cur[i + 1];
        out[i + 1] = cur[i];
      }
    }
    std::swap(prev, cur);
  }
  return true;
}

}  // namespace

Image decode_png_libspng(const ImageBytes& b, const LoadOptions& options) {
  scan_chunks(b);
  SpngContext ctx = open_spng(b);
  const PngLayout l = read_layout(ctx.get(), b);
  check_pixel_limit(b, l.ihdr.width, l.ihdr.height, options);
  Image image(int(l.ihdr.width), int(l.ihdr.height), l.channels, l.bits);
  size_t size = 0;
  if (int err = spng_decoded_image_size(ctx.get(), l.fmt, &size)) fail_spng(b, err);
  if (size != image.byte_size()) fail_spng(b, SPNG_EINTERNAL);
  void* dst = l.bits == 16 ? static_cast<void*>(image.data16()) : static_cast<void*>(image.data8());
  if (int err = spng_decode_image(ctx.get(), dst, size, l.fmt, 0)) fail_spng(b, err);
  return image;
}

Image decode_png(const ImageBytes& b, const LoadOptions& options, uint8_t* scratch) {
  PngLayout l;
  {
    SpngContext ctx = open_spng(b);
    l = read_layout(ctx.get(), b);
  }
  check_pixel_limit(b, l.ihdr.width, l.ihdr.height, options);
  const std::vector<Piece> pieces = scan_chunks(b);
  if (fast_path_applies(l)) {
    Image image;
    bool moved = false;
    if (decode_fast(b, l, pieces, scratch, image, moved)) return image;
    image = Image();
    // Otherwise libspng decodes it (or names what is wrong), unless the
    // bytes it would read were moved.
    if (moved) fail(b, "is not a valid PNG (corrupt image data)");
  }
  return decode_png_libspng(b, options);
}

ImageHeader probe_png(const ImageBytes& b) {
  SpngContext ctx = open_spng(b);
  const PngLayout l = read_layout(ctx.get(), b);
  return ImageHeader{int(l.ihdr.width), int(l.ihdr.height), l.channels, l.bits};
}

}  // namespace lf::detail
