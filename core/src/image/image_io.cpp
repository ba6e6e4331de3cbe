#include "lfview/image/image_io.hpp"

#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstring>

#include "image/codecs.hpp"
#include "image/image_file.hpp"
#include "lfview/util/atomic_file.hpp"
#include "lfview/util/error.hpp"

namespace lf {
namespace {

using detail::ImageBytes;
using detail::ImageFormat;

Image decode(const ImageBytes& b, const LoadOptions& options, uint8_t* scratch) {
  switch (detail::detect_format(b)) {
    case ImageFormat::png:
      return detail::decode_png(b, options, scratch);
    case ImageFormat::jpeg:
      return detail::decode_jpeg(b, options);
    case ImageFormat::tiff:
      return detail::decode_tiff(b, options);
    case ImageFormat::bmp:
      return detail::decode_bmp_or_tga(ImageFormat::bmp, b, options);
    case ImageFormat::tga:
      return detail::decode_bmp_or_tga(ImageFormat::tga, b, options);
  }
  throw std::logic_error("unhandled image format");
}

ImageHeader probe(const ImageBytes& b, int fd) {
  switch (detail::detect_format(b)) {
    case ImageFormat::png:
      return detail::probe_png(b);
    case ImageFormat::jpeg:
      return detail::probe_jpeg(b);
    case ImageFormat::tiff:
      return detail::probe_tiff(b, fd);
    case ImageFormat::bmp:
      return detail::probe_bmp_or_tga(ImageFormat::bmp, b);
    case ImageFormat::tga:
      return detail::probe_bmp_or_tga(ImageFormat::tga, b);
  }
  throw std::logic_error("unhandled image format");
}

std::string lower_extension(const std::string& path) {
  const size_t slash = path.find_last_of('/'), dot = path.find_last_of('.');
  if (dot == std::string::npos || (slash != std::string::npos && dot < slash)) return "";
  std::string ext = path.substr(dot);
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return std::tolower(c); });
  return ext;
}

enum class OutputFormat { png, tiff, stdout_png };

OutputFormat output_format(const std::string& path) {
  if (path == "-") return OutputFormat::stdout_png;
  const std::string ext = lower_extension(path);
  if (ext == ".png") return OutputFormat::png;
  if (ext == ".tif" || ext == ".tiff") return OutputFormat::tiff;
  throw InputError(
      "cannot write '" + path + "': " +
      (ext.empty() ? std::string("no extension") : "'" + ext + "' is not a format lfview writes") +
      "; use .png, .tif or .tiff, or - for a PNG on standard output");
}

void write_all(int fd, const void* data, size_t size, const std::string& name) {
  const char* p = static_cast<const char*>(data);
  while (size > 0) {
    const ssize_t n = ::write(fd, p, size);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) throw InputError("cannot write " + name + ": " + std::strerror(errno));
    p += n;
    size -= size_t(n);
  }
}

void check_savable(const std::string& path, const Image& image) {
  if (image.empty()) throw InputError("cannot write '" + path + "': the image is empty");
}

void png_to_stdout(const Image& image, const SaveOptions& options) {
  if (isatty(STDOUT_FILENO))
    throw InputError("-o -: standard output is a terminal; redirect it to a file or a pipe");
  detail::encode_png(image, options.png_level, [](const void* data, size_t size) {
    write_all(STDOUT_FILENO, data, size, "to standard output");
  });
}

}  // namespace

Image decode_image(const uint8_t* bytes, size_t size, const LoadOptions& options,
                   const std::string& name) {
  return decode(ImageBytes{bytes, size, size, name}, options, nullptr);
}

Image load_image(const std::string& path, const LoadOptions& options) {
  const detail::ImageFile file(path);
  // No image within the pixel limit needs more bytes than its 16-bit RGBA
  // samples stored raw, plus room for headers and metadata.
  const uint64_t largest = options.max_pixels * 8 + (uint64_t(64) << 20);
  if (file.size() > largest)
    throw InputError("'" + path + "' has " + std::to_string(file.size()) +
                     " bytes, more than any image within the pixel limit of " +
                     std::to_string(options.max_pixels) + " (--max-pixels) can have");
  // Only PNG is decoded from memory; the others stream from the file.
  std::vector<uint8_t> head(size_t(std::min<uint64_t>(file.size(), 64 << 10)));
  file.read_at(0, head.data(), head.size());
  const ImageBytes prefix{head.data(), head.size(), file.size(), path};
  switch (detail::detect_format(prefix)) {
    case ImageFormat::png:
      break;
    case ImageFormat::jpeg:
      return detail::decode_jpeg(prefix, options, file.fd());
    case ImageFormat::tiff:
      return detail::decode_tiff(prefix, options, file.fd());
    case ImageFormat::bmp:
      return detail::decode_bmp_or_tga(ImageFormat::bmp, prefix, options, file.fd());
    case ImageFormat::tga:
      return detail::decode_bmp_or_tga(ImageFormat::tga, prefix, options, file.fd());
  }
  detail::ByteBuffer bytes(size_t(file.size()));
  file.read_at(0, bytes.data(), bytes.size());
  // The buffer is ours: the PNG decoder may gather its IDAT chunks in place.
  return decode(ImageBytes{bytes.data(), bytes.size(), file.size(), path}, options, bytes.data());
}

ImageHeader probe_image(const std::string& path) {
  const detail::ImageFile file(path);
  // Headers are read from a prefix of the file, doubled while it is too
  // short for them; TIFF's directory, which may lie anywhere, is read by
  // libtiff itself.
  size_t prefix = size_t(std::min<uint64_t>(file.size(), 64 << 10));
  for (;;) {
    std::vector<uint8_t> bytes(prefix);
    file.read_at(0, bytes.data(), prefix);
    try {
      return probe(ImageBytes{bytes.data(), prefix, file.size(), path}, file.fd());
    } catch (const InputError&) {
      if (prefix == file.size()) throw;
      prefix = size_t(std::min<uint64_t>(file.size(), uint64_t(prefix) * 4));
    }
  }
}

void check_output_name(const std::string& path) {
  output_format(path);
}

void save_png(const std::string& path, const Image& image, const SaveOptions& options) {
  check_savable(path, image);
  AtomicFile file(path);
  detail::encode_png(image, options.png_level, [&](const void* data, size_t size) {
    if (std::fwrite(data, 1, size, file.get()) != size)
      throw InputError("cannot write '" + path + "': " + std::strerror(errno));
  });
  file.commit();
}

void save_image(const std::string& path, const Image& image, const SaveOptions& options) {
  const OutputFormat format = output_format(path);
  check_savable(path, image);
  switch (format) {
    case OutputFormat::stdout_png:
      png_to_stdout(image, options);
      return;
    case OutputFormat::png:
      save_png(path, image, options);
      return;
    case OutputFormat::tiff: {
      AtomicFile file(path);
      std::fflush(file.get());
      detail::encode_tiff(image, options.png_level, fileno(file.get()), path);
      file.commit();
      return;
    }
  }
}

void save_text_atomically(const std::string& path, const std::string& text) {
  AtomicFile file(path);
  if (std::fwrite(text.data(), 1, text.size(), file.get()) != text.size())
    throw InputError("cannot write '" + path + "': " + std::strerror(errno));
  file.commit();
}

}  // namespace lf
