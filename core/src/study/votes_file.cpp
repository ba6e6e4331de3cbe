#include "lfview/study/votes_file.hpp"

#include <fcntl.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <ctime>
#include <filesystem>

#include "lfview/util/atomic_file.hpp"
#include "lfview/util/csv.hpp"
#include "lfview/util/error.hpp"

namespace lf {

ssize_t FileSystemCalls::write(int fd, const void* data, size_t size) {
  return ::write(fd, data, size);
}
int FileSystemCalls::fsync(int fd) {
  return ::fsync(fd);
}
int FileSystemCalls::ftruncate(int fd, off_t length) {
  return ::ftruncate(fd, length);
}

size_t complete_length(const std::string& text) {
  const size_t last = text.rfind('\n');
  return last == std::string::npos ? 0 : last + 1;
}

std::string format_utc(int64_t unix_ms) {
  int64_t secs = unix_ms / 1000, ms = unix_ms % 1000;
  if (ms < 0) ms += 1000, secs -= 1;
  const std::time_t t = std::time_t(secs);
  std::tm tm{};
  gmtime_r(&t, &tm);
  char buf[64];
  std::snprintf(buf, sizeof buf, "%04d-%02d-%02dT%02d:%02d:%02d.%03dZ", tm.tm_year + 1900,
                tm.tm_mon + 1, tm.tm_mday, tm.tm_hour, tm.tm_min, tm.tm_sec, int(ms));
  return buf;
}

namespace {

std::string slurp_fd(int fd, const std::string& path) {
  std::string text;
  char buf[65536];
  off_t at = 0;
  for (;;) {
    const ssize_t n = pread(fd, buf, sizeof buf, at);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) throw InputError("cannot read votes file '" + path + "': " + std::strerror(errno));
    if (n == 0) break;
    text.append(buf, size_t(n));
    at += n;
  }
  return text;
}

}  // namespace

std::vector<VoteRow> parse_votes(const std::string& text, const std::string& source,
                                 std::vector<std::string>* problems) {
  bool complete = true;
  const std::vector<CsvRecord> records =
      parse_csv(text, source, &complete);  // refuses unreadable records
  require_votes_header(records, source);
  std::vector<VoteRow> rows;
  for (size_t i = 1; i < records.size(); ++i) {
    const CsvRecord& rec = records[i];
    std::string problem = parse_vote_row(rec, rows.emplace_back());
    if (problem.empty() && i + 1 == records.size() && !complete)
      problem = "the last row has no line break (a write that did not finish?)";
    if (problem.empty()) continue;
    rows.pop_back();
    const std::string message = source + ":" + std::to_string(rec.line) + ": " + problem;
    if (!problems) throw InputError(message);
    problems->push_back(message);
  }
  return rows;
}

std::vector<VoteRow> read_votes_file(const std::string& path, std::vector<std::string>* problems) {
  return parse_votes(read_text_file(path), path, problems);
}

VotesFile::VotesFile(const std::string& path, std::shared_ptr<FileSystemCalls> calls)
    : path_(path), calls_(calls ? std::move(calls) : std::make_shared<FileSystemCalls>()) {
  const bool existed = std::filesystem::exists(path);
  // O_APPEND: every write goes to the end; there is no O_TRUNC anywhere.
  fd_ = ::open(path.c_str(), O_RDWR | O_APPEND | O_CREAT | O_CLOEXEC, 0644);
  if (fd_ < 0)
    throw InputError("cannot open votes file '" + path +
                     "' for appending: " + std::strerror(errno));
  if (flock(fd_, LOCK_EX | LOCK_NB) != 0) {
    const int e = errno;
    ::close(fd_);
    fd_ = -1;
    throw InputError("votes file '" + path + "' is in use by another lfview vote" +
                     (e == EWOULDBLOCK ? "" : std::string(" (") + std::strerror(e) + ")"));
  }
  try {
    const std::string text = slurp_fd(fd_, path);
    const size_t keep = complete_length(text);
    if (keep < text.size()) repair_torn_tail(text, keep);
    if (keep == 0) {
      pending_text_ = std::string(kVotesHeader) + "\n";
      if (!flush_pending())
        throw InputError("cannot write the header of votes file '" + path + "': " + error_);
      if (!existed) {  // make the new directory entry durable too
        const std::string dir = std::filesystem::absolute(path).parent_path().string();
        const int dfd = ::open(dir.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
        if (dfd >= 0) ::fsync(dfd), ::close(dfd);
      }
    } else {
      rows_ = parse_votes(text.substr(0, keep), path);
      saved_size_ = off_t(keep);
    }
  } catch (...) {
    ::close(fd_);
    fd_ = -1;
    throw;
  }
}

// The torn bytes go to PATH.torn-TIME first (so nothing is lost), then the
// file is cut back to its last complete line. If they cannot be kept (a full
// disk), the note carries them to the terminal instead.
void VotesFile::repair_torn_tail(const std::string& text, size_t keep) {
  const std::string torn = text.substr(keep);
  const std::time_t now = std::time(nullptr);
  std::tm tm{};
  gmtime_r(&now, &tm);
  char stamp[32];
  std::strftime(stamp, sizeof stamp, "%Y%m%dT%H%M%SZ", &tm);
  std::string kept = path_ + ".torn-" + stamp;
  for (int n = 2; std::filesystem::exists(kept); ++n)
    kept = path_ + ".torn-" + stamp + "-" + std::to_string(n);
  std::string where;
  try {
    AtomicFile file(kept);
    if (std::fwrite(torn.data(), 1, torn.size(), file.get()) != torn.size())
      throw InputError("cannot write '" + kept + "': " + std::strerror(errno));
    file.commit();
    where = "kept in " + kept;
  } catch (const InputError& e) {
    where = "not kept (" + std::string(e.what()) + "); they were: " + torn;
  }
  if (calls_->ftruncate(fd_, off_t(keep)) != 0 || calls_->fsync(fd_) != 0)
    throw InputError("votes file '" + path_ + "' ends in an unfinished " +
                     (keep ? "row" : "header") +
                     " that cannot be cut off: " + std::strerror(errno));
  const std::string what = keep == 0 ? "its header was cut short" : "its last row was cut short";
  repair_note_ =
      "votes file '" + path_ + "': " + what +
      " (a write that did not finish, never a saved vote): " + std::to_string(torn.size()) +
      " bytes removed and " + where;
}

VotesFile::~VotesFile() {
  if (fd_ >= 0) ::close(fd_);
}

bool VotesFile::save(const VoteRow& row) {
  if (pending()) return retry();  // one vote at a time: finish the one in flight first
  pending_row_ = row;
  pending_row_.line = 0;
  pending_text_ = format_vote_row(row);
  pending_is_row_ = true;
  return flush_pending();
}

bool VotesFile::retry() {
  return !pending() || flush_pending();
}

// Writes the pending text, then fsyncs; a short write goes on where it
// stopped. After a failure (a full disk leaves part of the row) the file is cut
// back to its last saved row at once and again before each retry, which then
// writes the whole row anew: a kill or quit meanwhile leaves no partial row,
// and a row is never doubled. A failed fsync also rewrites the row (its pages
// may have been dropped), never trusting a second fsync of the same bytes.
bool VotesFile::flush_pending() {
  if (dirty_) {
    if (calls_->ftruncate(fd_, saved_size_) != 0) {
      error_ = std::string("cannot cut back the unfinished row: ") + std::strerror(errno);
      return false;
    }
    dirty_ = false;
  }
  auto failed = [this](const std::string& why) {
    error_ = why;
    dirty_ = true;
    if (calls_->ftruncate(fd_, saved_size_) == 0) dirty_ = false;
    return false;
  };
  size_t written = 0;
  while (written < pending_text_.size()) {
    const ssize_t n =
        calls_->write(fd_, pending_text_.data() + written, pending_text_.size() - written);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) {
      dirty_ = true;
      return failed(n < 0 ? std::strerror(errno) : "nothing was written");
    }
    dirty_ = true;
    written += size_t(n);
  }
  if (calls_->fsync(fd_) != 0)
    return failed(std::string("cannot flush to disk: ") + std::strerror(errno));
  dirty_ = false;
  saved_size_ += off_t(pending_text_.size());
  if (pending_is_row_) rows_.push_back(pending_row_);
  pending_text_.clear();
  error_.clear();
  return true;
}

}  // namespace lf
