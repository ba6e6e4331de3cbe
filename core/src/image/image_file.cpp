#include "image/image_file.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

#include "lfview/image/huge_page_allocator.hpp"
#include "lfview/util/error.hpp"

namespace lf::detail {
namespace {

const char* kind_of(mode_t mode) {
  if (S_ISDIR(mode)) return "a directory";
  if (S_ISFIFO(mode)) return "a FIFO";
  if (S_ISCHR(mode)) return "a character device";
  if (S_ISBLK(mode)) return "a block device";
  if (S_ISSOCK(mode)) return "a socket";
  return "not a regular file";
}

[[noreturn]] void refuse(const std::string& path, mode_t mode) {
  throw InputError("'" + path + "' is " + kind_of(mode) + ", not an image file");
}

}  // namespace

ImageFile::ImageFile(const std::string& path) : path_(path) {
  struct stat st {};
  if (stat(path.c_str(), &st) != 0)
    throw InputError("cannot open '" + path + "': " + std::strerror(errno));
  if (!S_ISREG(st.st_mode)) refuse(path, st.st_mode);
  // O_NONBLOCK: should the name be swapped for a FIFO after the stat, open
  // still returns at once, and fstat below refuses it.
  fd_ = open(path.c_str(), O_RDONLY | O_NONBLOCK | O_NOCTTY | O_CLOEXEC);
  if (fd_ < 0) throw InputError("cannot open '" + path + "': " + std::strerror(errno));
  if (fstat(fd_, &st) != 0 || !S_ISREG(st.st_mode)) {
    close(fd_);
    refuse(path, st.st_mode);
  }
  size_ = uint64_t(st.st_size);
}

ImageFile::~ImageFile() {
  if (fd_ >= 0) close(fd_);
}

void ImageFile::read_at(uint64_t offset, void* dst, size_t n) const {
  auto* out = static_cast<char*>(dst);
  while (n > 0) {
    const ssize_t got = pread(fd_, out, n, off_t(offset));
    if (got < 0 && errno == EINTR) continue;
    if (got < 0) throw InputError("cannot read '" + path_ + "': " + std::strerror(errno));
    if (got == 0) throw InputError("'" + path_ + "' became shorter while it was read");
    out += got;
    offset += uint64_t(got);
    n -= size_t(got);
  }
}

ByteBuffer::ByteBuffer(size_t size)
    : data_(static_cast<uint8_t*>(huge_page_allocate(size ? size : 1))), size_(size) {}

ByteBuffer::~ByteBuffer() {
  huge_page_release(data_, size_ ? size_ : 1);  // file bytes: not kept for reuse
}

}  // namespace lf::detail
