#include "lfview/util/atomic_file.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <vector>

#include "lfview/util/error.hpp"

namespace lf {
namespace {

// "dir/.name.tmp-XXXXXX": hidden, in the target's folder (rename stays on one
// file system), with mkstemp's random suffix.
std::string temp_template(const std::string& path) {
  const std::filesystem::path p(path);
  const std::filesystem::path dir =
      p.has_parent_path() ? p.parent_path() : std::filesystem::path(".");
  return (dir / ("." + p.filename().string() + ".tmp-XXXXXX")).string();
}

[[noreturn]] void fail(const std::string& path, int err) {
  throw InputError("cannot write '" + path + "': " + std::strerror(err));
}

// The mode a replaced target had, or the default (0666 less the umask).
mode_t mode_for(const std::string& target) {
  struct stat st {};
  if (stat(target.c_str(), &st) == 0 && S_ISREG(st.st_mode)) return st.st_mode & 07777;
  const mode_t mask = umask(0);
  umask(mask);
  return 0666 & ~mask;
}

void refuse_directory(const std::string& path) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec))
    throw InputError("cannot write '" + path + "': it is a directory; give a file name");
}

}  // namespace

AtomicFile::AtomicFile(const std::string& path) : path_(path), tmp_(temp_template(path)) {
  refuse_directory(path);
  std::vector<char> name(tmp_.begin(), tmp_.end());
  name.push_back('\0');
  const int fd = mkstemp(name.data());
  if (fd < 0) fail(path, errno);
  tmp_ = name.data();
  file_ = fdopen(fd, "wb");
  if (!file_) {
    const int err = errno;
    close(fd);
    unlink(tmp_.c_str());
    fail(path, err);
  }
}

AtomicFile::~AtomicFile() {
  if (file_) std::fclose(file_);
  if (!committed_) unlink(tmp_.c_str());
}

void AtomicFile::commit() {
  int err = 0;
  if (std::fflush(file_) != 0 || fchmod(fileno(file_), mode_for(path_)) != 0 ||
      fsync(fileno(file_)) != 0)
    err = errno;
  if (std::fclose(file_) != 0 && !err) err = errno;
  file_ = nullptr;
  if (err) fail(path_, err);
  if (std::rename(tmp_.c_str(), path_.c_str()) != 0) fail(path_, errno);
  committed_ = true;
}

PrivateTempDir::PrivateTempDir(const std::string& target) : target_(target) {
  refuse_directory(target);
  std::string tmpl = temp_template(target);
  std::vector<char> name(tmpl.begin(), tmpl.end());
  name.push_back('\0');
  if (!mkdtemp(name.data())) fail(target, errno);
  dir_ = name.data();
  file_ = dir_ + "/" + std::filesystem::path(target).filename().string();
}

PrivateTempDir::~PrivateTempDir() {
  std::error_code ec;
  std::filesystem::remove_all(dir_, ec);
}

void PrivateTempDir::publish() {
  struct stat st {};
  if (lstat(file_.c_str(), &st) != 0 || !S_ISREG(st.st_mode) || st.st_size == 0)
    throw InputError("cannot write '" + target_ + "': nothing was written");
  if (chmod(file_.c_str(), mode_for(target_)) != 0) fail(target_, errno);
  if (std::rename(file_.c_str(), target_.c_str()) != 0) fail(target_, errno);
}

}  // namespace lf
