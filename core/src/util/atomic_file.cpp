#include "lfview/util/atomic_file.hpp"

#include <dirent.h>
#include <fcntl.h>
#include <limits.h>
#include <pthread.h>
#include <signal.h>
#include <sys/stat.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <vector>

#include "lfview/util/error.hpp"

namespace lf {
namespace {

// The registry of live temporaries, read by the signal handler: fixed slots
// of plain memory and atomics only (async-signal-safe). A slot's path is
// written only while the slot is Creating, with the interrupting signals
// blocked in that thread; the handler waits out a slot that another thread
// is creating or publishing (a few system calls), so no temporary it could
// miss exists.
enum SlotState : int { kFree, kCreating, kLive, kPublishing };
constexpr int kSlots = 256;
constexpr int kSignals[] = {SIGINT, SIGTERM, SIGHUP};
struct Slot {
  std::atomic<int> state{kFree};
  bool directory = false;  // removed after the files (rmdir)
  bool purge = false;      // a directory whose files are removed first (StagingFolder)
  char path[PATH_MAX];
};
Slot g_slots[kSlots];
static_assert(std::atomic<int>::is_always_lock_free);

// Unlinks every entry of a flat folder with system calls only (no opendir:
// it allocates). Entries removed while reading may shift the listing, so the
// folder is read again until nothing is left to remove.
void purge_directory(const char* path) {
  const int fd = open(path, O_RDONLY | O_DIRECTORY | O_NOFOLLOW | O_CLOEXEC);
  if (fd < 0) return;
  alignas(dirent64) char buffer[4096];
  for (int pass = 0; pass < 1000; ++pass) {
    bool removed = false;
    lseek(fd, 0, SEEK_SET);
    for (;;) {
      const ssize_t n = getdents64(fd, buffer, sizeof buffer);
      if (n <= 0) break;
      for (ssize_t at = 0; at < n;) {
        const auto* d = reinterpret_cast<const dirent64*>(buffer + at);
        at += d->d_reclen;
        const char* name = d->d_name;
        if (name[0] == '.' && (name[1] == 0 || (name[1] == '.' && name[2] == 0))) continue;
        removed |= unlinkat(fd, name, 0) == 0;
      }
    }
    if (!removed) break;
  }
  close(fd);
}

void on_interrupt(int sig) {
  for (bool directories : {false, true})
    for (Slot& slot : g_slots) {
      for (long spins = 0; spins < 100000000; ++spins) {
        const int st = slot.state.load(std::memory_order_acquire);
        if (st != kCreating && st != kPublishing) break;
      }
      if (slot.state.load(std::memory_order_acquire) != kLive || slot.directory != directories)
        continue;
      if (directories) {
        if (slot.purge) purge_directory(slot.path);
        rmdir(slot.path);
      } else
        unlink(slot.path);
    }
  struct sigaction dfl {};
  dfl.sa_handler = SIG_DFL;
  sigemptyset(&dfl.sa_mask);
  sigaction(sig, &dfl, nullptr);
  raise(sig);  // delivered with the default action once this handler returns
}

// Holds the interrupting signals off in this thread for a scope.
class SignalsHeld {
 public:
  SignalsHeld() {
    sigset_t set;
    sigemptyset(&set);
    for (int sig : kSignals) sigaddset(&set, sig);
    pthread_sigmask(SIG_BLOCK, &set, &old_);
  }
  ~SignalsHeld() { pthread_sigmask(SIG_SETMASK, &old_, nullptr); }

 private:
  sigset_t old_;
};

// Runs make(name) (mkstemp or mkdtemp, which fill in the name's XXXXXX) on a
// name held in a registry slot, so that the temporary is never unlisted while
// it exists. Returns the slot, or -1 when none is free or the name is too long
// (the temporary is then made all the same, only not removed by a signal);
// `name` becomes the temporary's name, `ok` whether make succeeded.
template <class Make>
int make_registered(std::string& name, bool directory, Make make, bool& ok, int& err,
                    bool purge = false) {
  const SignalsHeld held;
  int slot = -1;
  for (int i = 0; i < kSlots && slot < 0 && name.size() < PATH_MAX; ++i) {
    int expected = kFree;
    if (g_slots[i].state.compare_exchange_strong(expected, kCreating)) slot = i;
  }
  std::vector<char> local(name.begin(), name.end());
  local.push_back('\0');
  char* buffer = slot >= 0 ? g_slots[slot].path : local.data();
  if (slot >= 0) {
    std::memcpy(buffer, local.data(), local.size());
    g_slots[slot].directory = directory;
    g_slots[slot].purge = purge;
  }
  ok = make(buffer);
  err = errno;
  if (ok) name = buffer;
  if (slot >= 0) g_slots[slot].state.store(ok ? kLive : kFree, std::memory_order_release);
  return ok ? slot : -1;
}

// Lists a path that another program will create (gnuplot's output).
int register_path(const std::string& path) {
  std::string name = path;
  bool ok = false;
  int err = 0;
  return make_registered(
      name, false, [](char*) { return true; }, ok, err);
}

void release(int slot) {
  if (slot >= 0) g_slots[slot].state.store(kFree, std::memory_order_release);
}

thread_local PublishGroup* t_group = nullptr;

// "dir/.name.tmp-XXXXXX": hidden, in the target's folder (rename stays on one
// file system), with mkstemp's random suffix.
std::string temp_template(const std::string& path) {
  const std::filesystem::path p(path);
  const std::filesystem::path dir =
      p.has_parent_path() ? p.parent_path() : std::filesystem::path(".");
  std::string name = ".";  // appended, not "." + ...: GCC 12's -Wrestrict false positive
  name += p.filename().string();
  name += ".tmp-XXXXXX";
  return (dir / name).string();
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
  int fd = -1, err = 0;
  bool made = false;
  slot_ = make_registered(
      tmp_, false, [&fd](char* name) { return (fd = mkstemp(name)) >= 0; }, made, err);
  if (fd < 0) fail(path, err);
  file_ = fdopen(fd, "wb");
  if (!file_) {
    const int e = errno;
    close(fd);
    unlink(tmp_.c_str());
    release(slot_);
    fail(path, e);
  }
}

AtomicFile::~AtomicFile() {
  if (file_) std::fclose(file_);
  if (!committed_) {
    unlink(tmp_.c_str());
    release(slot_);
  }
}

void AtomicFile::commit() {
  int err = 0;
  if (std::fflush(file_) != 0 || fchmod(fileno(file_), mode_for(path_)) != 0 ||
      fsync(fileno(file_)) != 0)
    err = errno;
  if (std::fclose(file_) != 0 && !err) err = errno;
  file_ = nullptr;
  if (err) fail(path_, err);
  if (t_group) {  // renamed with the rest of the group; the group owns it now
    t_group->staged_.push_back({tmp_, path_, slot_});
    committed_ = true;
    return;
  }
  if (std::rename(tmp_.c_str(), path_.c_str()) != 0) fail(path_, errno);
  committed_ = true;
  release(slot_);
}

void remove_temporaries_on_interrupt() {
  for (int sig : kSignals) {
    struct sigaction act {};
    act.sa_handler = on_interrupt;
    sigemptyset(&act.sa_mask);
    for (int other : kSignals) sigaddset(&act.sa_mask, other);
    sigaction(sig, &act, nullptr);
  }
}

PublishGroup::PublishGroup() : outer_(t_group) {
  t_group = this;
}

PublishGroup::~PublishGroup() {
  t_group = outer_;
  for (const Staged& s : staged_) {
    unlink(s.tmp.c_str());
    release(s.slot);
  }
}

void PublishGroup::publish() {
  std::vector<Staged> staged;
  staged.swap(staged_);
  const SignalsHeld held;
  for (const Staged& s : staged)
    if (s.slot >= 0) g_slots[s.slot].state.store(kPublishing, std::memory_order_release);
  std::string failed;
  int err = 0;
  for (const Staged& s : staged) {
    if (failed.empty() && std::rename(s.tmp.c_str(), s.target.c_str()) != 0) {
      failed = s.target;
      err = errno;
    }
    if (!failed.empty()) unlink(s.tmp.c_str());  // this one and the rest
    release(s.slot);
  }
  if (!failed.empty()) fail(failed, err);
}

PrivateTempDir::PrivateTempDir(const std::string& target) : target_(target) {
  refuse_directory(target);
  dir_ = temp_template(target);
  bool made = false;
  int err = 0;
  dir_slot_ = make_registered(
      dir_, true, [](char* name) { return mkdtemp(name) != nullptr; }, made, err);
  if (!made) fail(target, err);
  file_ = dir_ + "/" + std::filesystem::path(target).filename().string();
  file_slot_ = register_path(file_);
}

PrivateTempDir::~PrivateTempDir() {
  std::error_code ec;
  std::filesystem::remove_all(dir_, ec);
  release(file_slot_);
  release(dir_slot_);
}

void PrivateTempDir::publish() {
  struct stat st {};
  if (lstat(file_.c_str(), &st) != 0 || !S_ISREG(st.st_mode) || st.st_size == 0)
    throw InputError("cannot write '" + target_ + "': nothing was written");
  if (chmod(file_.c_str(), mode_for(target_)) != 0) fail(target_, errno);
  if (t_group) {
    // Within a group: moved over a registered temporary beside the target
    // (made by mkstemp, so no planted link is followed), renamed with the rest.
    std::string staged = temp_template(target_);
    int fd = -1, err = 0;
    bool made = false;
    const int slot = make_registered(
        staged, false, [&fd](char* name) { return (fd = mkstemp(name)) >= 0; }, made, err);
    if (!made) fail(target_, err);
    close(fd);
    if (std::rename(file_.c_str(), staged.c_str()) != 0) {
      err = errno;
      unlink(staged.c_str());
      release(slot);
      fail(target_, err);
    }
    t_group->staged_.push_back({staged, target_, slot});
    return;
  }
  if (std::rename(file_.c_str(), target_.c_str()) != 0) fail(target_, errno);
}

StagingFolder::StagingFolder(const std::string& target_dir) : target_dir_(target_dir) {
  dir_ = (std::filesystem::path(target_dir) / ".staging.tmp-XXXXXX").string();
  bool made = false;
  int err = 0;
  slot_ = make_registered(
      dir_, true, [](char* name) { return mkdtemp(name) != nullptr; }, made, err, true);
  if (!made) fail(target_dir, err);
  if (slot_ < 0) {  // a signal could not remove it: refuse rather than leave a set behind
    std::error_code ec;
    std::filesystem::remove(dir_, ec);
    throw InputError("cannot stage files in '" + target_dir + "': too many temporaries open");
  }
}

StagingFolder::~StagingFolder() {
  std::error_code ec;
  std::filesystem::remove_all(dir_, ec);
  release(slot_);
}

std::string StagingFolder::path(const std::string& name) const {
  return dir_ + "/" + name;
}

void StagingFolder::publish(const std::vector<std::string>& names) {
  {
    const SignalsHeld held;
    // Another thread's handler waits until the renames are done.
    g_slots[slot_].state.store(kPublishing, std::memory_order_release);
    std::string failed;
    int err = 0;
    for (const std::string& name : names) {
      const std::string target = target_dir_ + "/" + name;
      if (std::rename(path(name).c_str(), target.c_str()) != 0) {
        failed = target, err = errno;
        break;
      }
    }
    g_slots[slot_].state.store(kLive, std::memory_order_release);
    if (!failed.empty()) fail(failed, err);
  }
}

}  // namespace lf
