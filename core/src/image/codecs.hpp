#pragma once
// The image codecs behind image_io.cpp, one file each (png_decode.cpp,
// png_encode.cpp, jpeg_codec.cpp, tiff_codec.cpp, stb_codec.cpp). Every
// decoder works on bytes in memory, checks the header against the byte count
// and the pixel limit before it allocates, and throws lf::InputError naming
// `name`. Internal: the tests include it to compare fast paths with libspng.
// load_image decodes PNG from memory (its compressed bytes are small beside
// its pixels, and the fast path gathers IDAT in place) and streams the
// others from the file.
#include <cstddef>
#include <cstdint>
#include <functional>
#include <string>

#include "lfview/image/image.hpp"
#include "lfview/image/image_io.hpp"

namespace lf::detail {

// The bytes of one image file (or its first `size` bytes, when probing: then
// `file_size` is the whole file's, for the header's size checks).
struct ImageBytes {
  const uint8_t* data = nullptr;
  size_t size = 0;
  uint64_t file_size = 0;
  std::string name;  // the path, for messages
};

enum class ImageFormat { png, jpeg, bmp, tga, tiff };
const char* format_name(ImageFormat format);

// The format from the magic bytes (TGA, which has none, from a ".tga" name and
// a sane header). Other formats are refused with their name.
ImageFormat detect_format(const ImageBytes& bytes);

// Throws unless the image has at least one pixel.
void check_not_empty(const ImageBytes& bytes, uint64_t width, uint64_t height);
// Throws that, or the "more pixels than the limit" error.
void check_pixel_limit(const ImageBytes& bytes, uint64_t width, uint64_t height,
                       const LoadOptions& options);
[[noreturn]] void fail(const ImageBytes& bytes, const std::string& what);

// PNG. decode_png takes the fast path (the IDAT stream inflated by libdeflate,
// unfiltered in place) for non-interlaced 8/16-bit gray, gray+alpha, RGB and
// RGBA, and libspng for every other variant. `scratch`, when given, is
// bytes.data itself, writable: the fast path may then gather several IDAT
// chunks in place instead of copying them (no second copy of the input).
Image decode_png(const ImageBytes& bytes, const LoadOptions& options, uint8_t* scratch = nullptr);
Image decode_png_libspng(const ImageBytes& bytes, const LoadOptions& options);
ImageHeader probe_png(const ImageBytes& bytes);

// Writes a PNG through `sink`: rows filtered in parallel (the heuristic of the
// PNG specification: the filter with the smallest sum of absolute values),
// one zlib stream by libdeflate at `level` (0 = stored, 1 fastest .. 12).
using ByteSink = std::function<void(const void* data, size_t size)>;
void encode_png(const Image& image, int level, const ByteSink& sink);

// The decoders below read from `bytes` or, given a file (fd >= 0), stream from
// it (`bytes` then holds its first bytes): no copy of the file beside the image.
Image decode_jpeg(const ImageBytes& bytes, const LoadOptions& options, int fd = -1);
ImageHeader probe_jpeg(const ImageBytes& bytes);

Image decode_bmp_or_tga(ImageFormat format, const ImageBytes& bytes, const LoadOptions& options,
                        int fd = -1);
ImageHeader probe_bmp_or_tga(ImageFormat format, const ImageBytes& bytes);

// TIFF reads from memory or from an open file (fd >= 0), where libtiff reads
// only the directory it needs when probing.
Image decode_tiff(const ImageBytes& bytes, const LoadOptions& options, int fd = -1);
ImageHeader probe_tiff(const ImageBytes& bytes, int fd);
void encode_tiff(const Image& image, int level, int fd, const std::string& name);

}  // namespace lf::detail
