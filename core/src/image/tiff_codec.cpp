// TIFF through libtiff: 8/16-bit gray, gray+alpha, RGB and RGBA, strips or
// tiles, uncompressed, LZW, deflate or PackBits. libtiff's messages are
// collected per file (never printed) and the first error becomes the one line
// of the InputError.
#include <tiffio.h>
#include <unistd.h>

#include <cstdarg>
#include <cstdio>
#include <cstring>
#include <memory>
#include <mutex>
#include <vector>

#include "image/codecs.hpp"
#include "lfview/util/error.hpp"

namespace lf::detail {
namespace {

// Where libtiff reads: bytes in memory, or an open file.
struct Source {
  const uint8_t* data = nullptr;
  uint64_t size = 0;
  int fd = -1;
  uint64_t pos = 0;
  std::string error;  // libtiff's first error message
};

tsize_t read_proc(thandle_t h, tdata_t buf, tsize_t n) {
  auto* s = static_cast<Source*>(h);
  if (n <= 0 || s->pos >= s->size) return 0;
  const size_t count = size_t(std::min<uint64_t>(uint64_t(n), s->size - s->pos));
  if (s->fd >= 0) {
    const ssize_t got = pread(s->fd, buf, count, off_t(s->pos));
    if (got < 0) return -1;
    s->pos += uint64_t(got);
    return got;
  }
  std::memcpy(buf, s->data + s->pos, count);
  s->pos += count;
  return tsize_t(count);
}
tsize_t write_proc(thandle_t, tdata_t, tsize_t) {
  return -1;
}
toff_t seek_proc(thandle_t h, toff_t off, int whence) {
  auto* s = static_cast<Source*>(h);
  const uint64_t base = whence == SEEK_CUR ? s->pos : whence == SEEK_END ? s->size : 0;
  s->pos = base + off;
  return s->pos;
}
int close_proc(thandle_t) {
  return 0;
}
toff_t size_proc(thandle_t h) {
  return static_cast<Source*>(h)->size;
}
int map_proc(thandle_t h, tdata_t* base, toff_t* size) {
  auto* s = static_cast<Source*>(h);
  if (s->fd >= 0) return 0;
  *base = const_cast<uint8_t*>(s->data);
  *size = s->size;
  return 1;
}
void unmap_proc(thandle_t, tdata_t, toff_t) {}

int on_error(TIFF*, void* user, const char* module, const char* fmt, va_list ap) {
  auto* s = static_cast<Source*>(user);
  if (s->error.empty()) {
    char text[512];
    std::vsnprintf(text, sizeof text, fmt, ap);
    s->error = std::string(module ? module : "libtiff") + ": " + text;
  }
  return 1;  // handled: libtiff prints nothing
}
int on_warning(TIFF*, void*, const char*, const char*, va_list) {
  return 1;
}

// Messages libtiff reports without a file (before one is opened) go nowhere.
void silence_global_handlers() {
  static std::once_flag once;
  std::call_once(once, [] {
    TIFFSetErrorHandler(nullptr);
    TIFFSetWarningHandler(nullptr);
  });
}

using Tiff = std::unique_ptr<TIFF, void (*)(TIFF*)>;

Tiff open_tiff(const ImageBytes& b, Source& source) {
  silence_global_handlers();
  std::unique_ptr<TIFFOpenOptions, void (*)(TIFFOpenOptions*)> opts(TIFFOpenOptionsAlloc(),
                                                                    TIFFOpenOptionsFree);
  TIFFOpenOptionsSetErrorHandlerExtR(opts.get(), on_error, &source);
  TIFFOpenOptionsSetWarningHandlerExtR(opts.get(), on_warning, &source);
  TIFFOpenOptionsSetMaxSingleMemAlloc(opts.get(), tmsize_t(1) << 30);
  // "rm": read, and no memory mapping of a file (it could change under us).
  Tiff tif(
      TIFFClientOpenExt(b.name.c_str(), source.fd >= 0 ? "rm" : "r", &source, read_proc, write_proc,
                        seek_proc, close_proc, size_proc, map_proc, unmap_proc, opts.get()),
      TIFFClose);
  if (!tif)
    fail(b, "is not a valid TIFF (" + (source.error.empty() ? "unreadable" : source.error) + ")");
  return tif;
}

struct Layout {
  uint32_t width = 0, height = 0;
  uint16_t bits = 1, channels = 1, photometric = 0, planar = PLANARCONFIG_CONTIG, format = 1,
           compression = COMPRESSION_NONE;
};

Layout read_layout(const ImageBytes& b, TIFF* tif) {
  Layout l;
  TIFFGetField(tif, TIFFTAG_IMAGEWIDTH, &l.width);
  TIFFGetField(tif, TIFFTAG_IMAGELENGTH, &l.height);
  TIFFGetFieldDefaulted(tif, TIFFTAG_BITSPERSAMPLE, &l.bits);
  TIFFGetFieldDefaulted(tif, TIFFTAG_SAMPLESPERPIXEL, &l.channels);
  TIFFGetFieldDefaulted(tif, TIFFTAG_PLANARCONFIG, &l.planar);
  TIFFGetFieldDefaulted(tif, TIFFTAG_SAMPLEFORMAT, &l.format);
  TIFFGetFieldDefaulted(tif, TIFFTAG_COMPRESSION, &l.compression);
  if (!TIFFGetField(tif, TIFFTAG_PHOTOMETRIC, &l.photometric))
    l.photometric = l.channels >= 3 ? PHOTOMETRIC_RGB : PHOTOMETRIC_MINISBLACK;
  if (l.bits != 8 && l.bits != 16)
    fail(b, "is a " + std::to_string(l.bits) + "-bit TIFF; lfview reads 8- and 16-bit TIFFs");
  if (l.format != SAMPLEFORMAT_UINT)
    fail(b, "has floating-point or signed TIFF samples; lfview reads unsigned 8/16-bit TIFFs");
  const bool gray = l.photometric == PHOTOMETRIC_MINISBLACK && (l.channels == 1 || l.channels == 2);
  const bool rgb = l.photometric == PHOTOMETRIC_RGB && (l.channels == 3 || l.channels == 4);
  if (!gray && !rgb)
    fail(b, "is a TIFF with " + std::to_string(l.channels) + " samples of photometric type " +
                std::to_string(l.photometric) +
                "; lfview reads gray (min-is-black), gray+alpha, RGB and RGBA TIFFs");
  switch (l.compression) {
    case COMPRESSION_NONE:
    case COMPRESSION_LZW:
    case COMPRESSION_ADOBE_DEFLATE:
    case COMPRESSION_DEFLATE:
    case COMPRESSION_PACKBITS:
      break;
    default:
      fail(b, "is a TIFF with compression " + std::to_string(l.compression) +
                  "; lfview reads uncompressed, LZW, deflate and PackBits TIFFs");
  }
  return l;
}

// The strips' or tiles' bytes must lie inside the file and be enough for the
// pixels claimed (the codecs above expand at most ~4096 times; none, never).
void check_size(const ImageBytes& b, TIFF* tif, const Layout& l) {
  const bool tiled = TIFFIsTiled(tif);
  const uint32_t count = tiled ? TIFFNumberOfTiles(tif) : TIFFNumberOfStrips(tif);
  uint64_t* offsets = nullptr;
  uint64_t* sizes = nullptr;
  if (!TIFFGetField(tif, tiled ? TIFFTAG_TILEOFFSETS : TIFFTAG_STRIPOFFSETS, &offsets) ||
      !TIFFGetField(tif, tiled ? TIFFTAG_TILEBYTECOUNTS : TIFFTAG_STRIPBYTECOUNTS, &sizes) ||
      !offsets || !sizes)
    fail(b, "is not a valid TIFF (no strip or tile offsets)");
  uint64_t total = 0;
  for (uint32_t i = 0; i < count; ++i) {
    if (offsets[i] > b.file_size || sizes[i] > b.file_size - offsets[i])
      fail(b, "is a truncated TIFF (its image data lies beyond the end of the file)");
    total += sizes[i];
  }
  const uint64_t raw = uint64_t(l.width) * l.height * l.channels * (l.bits / 8);
  const uint64_t need = l.compression == COMPRESSION_NONE ? raw : raw / 4096;
  if (total < need)
    fail(b, "is a truncated TIFF: " + std::to_string(total) + " bytes of image data cannot hold " +
                std::to_string(l.width) + "x" + std::to_string(l.height) + " pixels");
}

// Copies a decoded block (strip or tile; one sample plane or all) into the
// image: block rows y0.., columns x0.., `block_w` pixels wide.
void place(const uint8_t* block, uint32_t block_w, uint32_t block_h, uint32_t x0, uint32_t y0,
           int plane, const Layout& l, Image& image) {
  const size_t sample = l.bits / 8, px = size_t(l.channels) * sample;
  const size_t block_px = plane < 0 ? px : sample;
  uint8_t* out = l.bits == 16 ? reinterpret_cast<uint8_t*>(image.data16()) : image.data8();
  const uint32_t w = std::min(block_w, l.width - x0), h = std::min(block_h, l.height - y0);
  for (uint32_t y = 0; y < h; ++y) {
    const uint8_t* in = block + size_t(y) * block_w * block_px;
    uint8_t* dst = out + (size_t(y0 + y) * l.width + x0) * px;
    if (plane < 0) {
      std::memcpy(dst, in, size_t(w) * px);
    } else {
      for (uint32_t x = 0; x < w; ++x)
        std::memcpy(dst + x * px + size_t(plane) * sample, in + x * sample, sample);
    }
  }
}

void read_pixels(const ImageBytes& b, TIFF* tif, const Source& source, const Layout& l,
                 Image& image) {
  const int planes = l.planar == PLANARCONFIG_SEPARATE ? l.channels : 1;
  auto failed = [&] {
    fail(b, "is not a valid TIFF (" +
                (source.error.empty() ? "unreadable image data" : source.error) + ")");
  };
  if (TIFFIsTiled(tif)) {
    uint32_t tw = 0, th = 0;
    TIFFGetField(tif, TIFFTAG_TILEWIDTH, &tw);
    TIFFGetField(tif, TIFFTAG_TILELENGTH, &th);
    std::vector<uint8_t> tile(size_t(TIFFTileSize64(tif)));
    if (tile.empty() || tw == 0 || th == 0) failed();
    for (int p = 0; p < planes; ++p)
      for (uint32_t y = 0; y < l.height; y += th)
        for (uint32_t x = 0; x < l.width; x += tw) {
          if (TIFFReadTile(tif, tile.data(), x, y, 0, uint16_t(p)) < 0) failed();
          place(tile.data(), tw, th, x, y, planes > 1 ? p : -1, l, image);
        }
    return;
  }
  uint32_t rows = l.height;
  TIFFGetFieldDefaulted(tif, TIFFTAG_ROWSPERSTRIP, &rows);
  rows = std::min(rows == 0 ? l.height : rows, l.height);
  std::vector<uint8_t> strip(size_t(TIFFStripSize64(tif)));
  if (strip.empty()) failed();
  const uint32_t per_plane = (l.height + rows - 1) / rows;
  for (int p = 0; p < planes; ++p)
    for (uint32_t s = 0; s < per_plane; ++s) {
      const uint32_t y = s * rows;
      const tmsize_t want = tmsize_t(std::min(rows, l.height - y)) * l.width *
                            (planes > 1 ? 1 : l.channels) * (l.bits / 8);
      if (TIFFReadEncodedStrip(tif, uint32_t(p) * per_plane + s, strip.data(), want) != want)
        failed();
      place(strip.data(), l.width, rows, 0, y, planes > 1 ? p : -1, l, image);
    }
}

}  // namespace

Image decode_tiff(const ImageBytes& b, const LoadOptions& options, int fd) {
  Source source{b.data, fd >= 0 ? b.file_size : b.size, fd, 0, {}};
  Tiff tif = open_tiff(b, source);
  const Layout l = read_layout(b, tif.get());
  check_pixel_limit(b, l.width, l.height, options);
  check_size(b, tif.get(), l);
  Image image(int(l.width), int(l.height), l.channels, l.bits);
  read_pixels(b, tif.get(), source, l, image);
  return image;
}

ImageHeader probe_tiff(const ImageBytes& b, int fd) {
  Source source{b.data, fd >= 0 ? b.file_size : b.size, fd, 0, {}};
  Tiff tif = open_tiff(b, source);
  const Layout l = read_layout(b, tif.get());
  check_size(b, tif.get(), l);
  return ImageHeader{int(l.width), int(l.height), l.channels, l.bits};
}

void encode_tiff(const Image& image, int level, int fd, const std::string& name) {
  silence_global_handlers();
  Source source;  // collects libtiff's messages
  std::unique_ptr<TIFFOpenOptions, void (*)(TIFFOpenOptions*)> opts(TIFFOpenOptionsAlloc(),
                                                                    TIFFOpenOptionsFree);
  TIFFOpenOptionsSetErrorHandlerExtR(opts.get(), on_error, &source);
  TIFFOpenOptionsSetWarningHandlerExtR(opts.get(), on_warning, &source);
  const int own = dup(fd);  // TIFFClose closes it
  if (own < 0) throw InputError("cannot write '" + name + "': " + std::strerror(errno));
  TIFF* tif = TIFFFdOpenExt(own, name.c_str(), "w", opts.get());
  if (!tif) {
    close(own);
    throw InputError("cannot write '" + name + "': " + source.error);
  }
  const uint32_t w = uint32_t(image.width()), h = uint32_t(image.height());
  const uint16_t c = uint16_t(image.channels()), bits = uint16_t(image.bits());
  TIFFSetField(tif, TIFFTAG_IMAGEWIDTH, w);
  TIFFSetField(tif, TIFFTAG_IMAGELENGTH, h);
  TIFFSetField(tif, TIFFTAG_BITSPERSAMPLE, bits);
  TIFFSetField(tif, TIFFTAG_SAMPLESPERPIXEL, c);
  TIFFSetField(tif, TIFFTAG_PLANARCONFIG, PLANARCONFIG_CONTIG);
  TIFFSetField(tif, TIFFTAG_PHOTOMETRIC, c >= 3 ? PHOTOMETRIC_RGB : PHOTOMETRIC_MINISBLACK);
  if (c == 2 || c == 4) {
    const uint16_t extra = EXTRASAMPLE_UNASSALPHA;
    TIFFSetField(tif, TIFFTAG_EXTRASAMPLES, 1, &extra);
  }
  if (level > 0) {
    TIFFSetField(tif, TIFFTAG_COMPRESSION, COMPRESSION_ADOBE_DEFLATE);
    TIFFSetField(tif, TIFFTAG_PREDICTOR, PREDICTOR_HORIZONTAL);
    TIFFSetField(tif, TIFFTAG_ZIPQUALITY, std::min(level, 9));
  }
  const size_t row = size_t(w) * c * (bits / 8);
  const uint32_t rows = uint32_t(std::max<size_t>(1, (size_t(1) << 20) / row));  // ~1 MiB strips
  TIFFSetField(tif, TIFFTAG_ROWSPERSTRIP, rows);
  const uint8_t* data =
      bits == 16 ? reinterpret_cast<const uint8_t*>(image.data16()) : image.data8();
  bool ok = true;
  for (uint32_t y = 0, s = 0; ok && y < h; y += rows, ++s) {
    const size_t n = size_t(std::min(rows, h - y)) * row;
    // libtiff's API takes a non-const buffer; it only reads it (the
    // predictor works on its own copy).
    ok = TIFFWriteEncodedStrip(tif, s, const_cast<uint8_t*>(data) + size_t(y) * row, tmsize_t(n)) >=
         0;
  }
  ok = ok && TIFFWriteDirectory(tif);
  TIFFClose(tif);
  if (!ok) throw InputError("cannot write '" + name + "': " + source.error);
}

}  // namespace lf::detail
