// JPEG decoding through libjpeg-turbo. Its errors leave through longjmp to
// the small C-style steps below (no C++ object lives across a setjmp), and
// its warnings count as errors: "premature end of data" is how libjpeg
// reports a truncated file, also one with an end marker appended.
#include <csetjmp>
#include <cstdio>
// jpeglib.h needs size_t and FILE declared first.
#include <jerror.h>
#include <jpeglib.h>
#include <unistd.h>

#include <algorithm>
#include <string>

#include "image/codecs.hpp"

namespace lf::detail {
namespace {

struct ErrorManager {
  jpeg_error_mgr pub;
  std::jmp_buf jump;
  char message[JMSG_LENGTH_MAX];
  int code;
};

[[noreturn]] void on_error(j_common_ptr cinfo) {
  auto* err = reinterpret_cast<ErrorManager*>(cinfo->err);
  err->code = err->pub.msg_code;
  err->pub.format_message(cinfo, err->message);
  std::longjmp(err->jump, 1);
}

void on_message(j_common_ptr cinfo, int level) {
  if (level < 0) on_error(cinfo);  // a warning: corrupt or truncated data
}

// The decompressor, destroyed on every way out; `file`, when streaming.
struct Decompressor {
  jpeg_decompress_struct cinfo{};
  ErrorManager err{};
  FILE* file = nullptr;
  Decompressor() {
    cinfo.err = jpeg_std_error(&err.pub);
    err.pub.error_exit = on_error;
    err.pub.emit_message = on_message;
  }
  ~Decompressor() {
    jpeg_destroy_decompress(&cinfo);
    if (file) std::fclose(file);
  }
};

// Each step returns false after an error (the message is in d.err).
bool read_header(Decompressor& d, const ImageBytes& b) {
  if (setjmp(d.err.jump)) return false;
  jpeg_create_decompress(&d.cinfo);
  if (d.file)
    jpeg_stdio_src(&d.cinfo, d.file);
  else
    jpeg_mem_src(&d.cinfo, b.data, (unsigned long)b.size);
  jpeg_read_header(&d.cinfo, TRUE);
  return true;
}

bool decode_rows(Decompressor& d, uint8_t* out, size_t row_bytes) {
  if (setjmp(d.err.jump)) return false;
  jpeg_start_decompress(&d.cinfo);
  while (d.cinfo.output_scanline < d.cinfo.output_height) {
    JSAMPROW row = out + size_t(d.cinfo.output_scanline) * row_bytes;
    jpeg_read_scanlines(&d.cinfo, &row, 1);
  }
  jpeg_finish_decompress(&d.cinfo);
  return true;
}

[[noreturn]] void fail_jpeg(const ImageBytes& b, const Decompressor& d) {
  if (d.err.code == JERR_BAD_PRECISION)
    fail(b, "is a " + std::to_string(d.cinfo.data_precision) +
                "-bit JPEG; lfview reads 8-bit JPEGs (convert it to a 16-bit PNG or TIFF)");
  fail(b, std::string("is not a valid JPEG (") + d.err.message + ")");
}

// Gray stays gray; YCbCr and RGB become RGB; CMYK is refused.
int output_channels(const ImageBytes& b, Decompressor& d) {
  switch (d.cinfo.jpeg_color_space) {
    case JCS_GRAYSCALE:
      d.cinfo.out_color_space = JCS_GRAYSCALE;
      return 1;
    case JCS_YCbCr:
    case JCS_RGB:
      d.cinfo.out_color_space = JCS_RGB;
      return 3;
    default:
      fail(b, "is a CMYK or YCCK JPEG; lfview reads gray and colour (RGB) JPEGs");
  }
}

// Every block of a Huffman-coded scan costs at least one bit (its DC code),
// so a file smaller than an eighth of its MCU count cannot hold the picture
// its header claims; checked before the pixels are allocated.
void check_size(const ImageBytes& b, const jpeg_decompress_struct& c) {
  if (c.arith_code) return;  // arithmetic coding has no such floor
  int hmax = 1, vmax = 1;
  for (int i = 0; i < c.num_components; ++i) {
    hmax = std::max(hmax, c.comp_info[i].h_samp_factor);
    vmax = std::max(vmax, c.comp_info[i].v_samp_factor);
  }
  const uint64_t mcus = (uint64_t(c.image_width) + 8 * hmax - 1) / (8 * hmax) *
                        ((uint64_t(c.image_height) + 8 * vmax - 1) / (8 * vmax));
  if (b.file_size < mcus / 8)
    fail(b, "is a truncated JPEG: " + std::to_string(b.file_size) + " bytes cannot hold " +
                std::to_string(c.image_width) + "x" + std::to_string(c.image_height) + " pixels");
}

}  // namespace

Image decode_jpeg(const ImageBytes& b, const LoadOptions& options, int fd) {
  Decompressor d;
  if (fd >= 0) {  // libjpeg's own stdio source, on a descriptor of our own from the start
    const int own = dup(fd);
    if (own < 0 || lseek(own, 0, SEEK_SET) != 0 || !(d.file = fdopen(own, "rb"))) {
      if (own >= 0 && !d.file) close(own);
      fail(b, "cannot be read");
    }
  }
  if (!read_header(d, b)) fail_jpeg(b, d);
  check_pixel_limit(b, d.cinfo.image_width, d.cinfo.image_height, options);
  check_size(b, d.cinfo);
  const int channels = output_channels(b, d);
  // Every row is decoded into it, or the decoding fails.
  Image image =
      Image::uninitialized(int(d.cinfo.image_width), int(d.cinfo.image_height), channels, 8);
  if (!decode_rows(d, image.data8(), size_t(image.width()) * channels)) fail_jpeg(b, d);
  return image;
}

ImageHeader probe_jpeg(const ImageBytes& b) {
  Decompressor d;
  if (!read_header(d, b)) fail_jpeg(b, d);
  check_size(b, d.cinfo);
  const int channels = output_channels(b, d);
  return ImageHeader{int(d.cinfo.image_width), int(d.cinfo.image_height), channels, 8};
}

}  // namespace lf::detail
