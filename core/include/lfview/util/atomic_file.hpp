#pragma once
// Output files that appear whole or not at all, and that cannot be redirected.
//
// The temporary is created beside the target by mkstemp (O_CREAT|O_EXCL, mode
// 0600), so a symlink or file planted at a predictable name is never opened or
// followed; the bytes are fsynced, the target's mode is kept when it exists,
// and the temporary is renamed over the target. Until commit() the target is
// untouched; a destroyed, uncommitted AtomicFile removes its temporary.
//
// Interrupted, nothing partial stays: every live temporary is in a registry
// that the handler of remove_temporaries_on_interrupt() unlinks.
#include <cstdio>
#include <string>
#include <vector>

namespace lf {

class AtomicFile {
 public:
  explicit AtomicFile(const std::string& path);
  ~AtomicFile();
  AtomicFile(const AtomicFile&) = delete;
  AtomicFile& operator=(const AtomicFile&) = delete;

  FILE* get() { return file_; }
  const std::string& temporary_path() const { return tmp_; }
  // Flushes, fsyncs and renames over the target; within a PublishGroup on
  // this thread the rename waits for the group's publish(). Throws
  // lf::InputError naming the target on any failure.
  void commit();

 private:
  std::string path_, tmp_;
  FILE* file_ = nullptr;
  int slot_ = -1;  // in the registry of live temporaries
  bool committed_ = false;
};

// Makes SIGINT, SIGTERM and SIGHUP first unlink every live temporary (an
// async-signal-safe handler), then take their default action again, so the
// process ends as it would have. lfview's main() calls it at start; a
// program with its own handlers for these signals should not.
void remove_temporaries_on_interrupt();

// Outputs that appear together or not at all (synth's lenslet image, maps,
// ground truth and sidecar; analyze's report): while a group is alive,
// AtomicFile::commit() and PrivateTempDir::publish() on its thread leave the
// finished temporary beside its target, unrenamed;
// publish() renames them all with SIGINT/SIGTERM/SIGHUP held off (a signal
// then waits for the whole set). A group destroyed unpublished removes them.
class PublishGroup {
 public:
  PublishGroup();
  ~PublishGroup();
  PublishGroup(const PublishGroup&) = delete;
  PublishGroup& operator=(const PublishGroup&) = delete;

  void publish();  // throws lf::InputError naming the target that failed

 private:
  friend class AtomicFile;
  friend class PrivateTempDir;
  struct Staged {
    std::string tmp, target;
    int slot;
  };
  std::vector<Staged> staged_;
  PublishGroup* outer_;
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
  int dir_slot_ = -1, file_slot_ = -1;  // in the registry of live temporaries
};

// A private folder (mkdtemp, mode 0700) inside `target_dir` for many files
// written in parallel (batch's images) and published together: each file is
// written to path(NAME) (with AtomicFile, so none is ever partial there
// either), then publish() renames them into target_dir with the interrupting
// signals held off. Interrupted before, the signal handler removes the folder
// with everything in it; destroyed, it removes what is left.
class StagingFolder {
 public:
  explicit StagingFolder(const std::string& target_dir);
  ~StagingFolder();
  StagingFolder(const StagingFolder&) = delete;
  StagingFolder& operator=(const StagingFolder&) = delete;

  std::string path(const std::string& name) const;
  // Renames path(N) to target_dir/N for every N; throws lf::InputError
  // naming the first target that failed.
  void publish(const std::vector<std::string>& names);

 private:
  std::string target_dir_, dir_;
  int slot_ = -1;  // in the registry of live temporaries
};

}  // namespace lf
