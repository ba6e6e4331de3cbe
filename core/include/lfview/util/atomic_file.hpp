#pragma once
// Output files that appear whole or not at all, and that cannot be redirected.
//
// The temporary is created beside the target by mkstemp (O_CREAT|O_EXCL, mode
// 0600), so a symlink or file planted at a predictable name is never opened or
// followed; the bytes are fsynced, the target's mode is kept when it exists,
// and the temporary is renamed over the target. Until commit() the target is
// untouched; a destroyed, uncommitted AtomicFile removes its temporary.
#include <cstdio>
#include <string>

namespace lf {

class AtomicFile {
 public:
  explicit AtomicFile(const std::string& path);
  ~AtomicFile();
  AtomicFile(const AtomicFile&) = delete;
  AtomicFile& operator=(const AtomicFile&) = delete;

  FILE* get() { return file_; }
  const std::string& temporary_path() const { return tmp_; }
  void commit();  // throws lf::InputError naming the target on any failure

 private:
  std::string path_, tmp_;
  FILE* file_ = nullptr;
  bool committed_ = false;
};

// A private folder (mode 0700, made by mkdtemp) beside `target`, for a helper
// program that writes its output by name (gnuplot): nobody else can plant a
// link inside it. publish() renames the file written there over the target,
// keeping the target's mode; the folder and anything left in it are removed
// on destruction.
class PrivateTempDir {
 public:
  explicit PrivateTempDir(const std::string& target);
  ~PrivateTempDir();
  PrivateTempDir(const PrivateTempDir&) = delete;
  PrivateTempDir& operator=(const PrivateTempDir&) = delete;

  // The path inside the folder that the helper should write.
  const std::string& file() const { return file_; }
  void publish();  // throws lf::InputError naming the target

 private:
  std::string target_, dir_, file_;
};

}  // namespace lf
