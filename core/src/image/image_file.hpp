#pragma once
// An image file opened for reading, refused unless it is a regular file: a
// FIFO, a device or a directory is never opened for a read that could block.
#include <cstddef>
#include <cstdint>
#include <string>

namespace lf::detail {

class ImageFile {
 public:
  explicit ImageFile(const std::string& path);  // throws InputError
  ~ImageFile();
  ImageFile(const ImageFile&) = delete;
  ImageFile& operator=(const ImageFile&) = delete;

  int fd() const { return fd_; }
  uint64_t size() const { return size_; }
  // Reads exactly n bytes at offset; throws InputError if the file ends first.
  void read_at(uint64_t offset, void* dst, size_t n) const;

 private:
  std::string path_;
  int fd_ = -1;
  uint64_t size_ = 0;
};

// A buffer of bytes on huge pages, not zero-filled (read into at once).
class ByteBuffer {
 public:
  explicit ByteBuffer(size_t size);
  ~ByteBuffer();
  ByteBuffer(const ByteBuffer&) = delete;
  ByteBuffer& operator=(const ByteBuffer&) = delete;
  uint8_t* data() { return data_; }
  size_t size() const { return size_; }

 private:
  uint8_t* data_ = nullptr;
  size_t size_ = 0;
};

}  // namespace lf::detail
