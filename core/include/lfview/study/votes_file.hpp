#pragma once
// The votes file (docs/session-format.md, spec voting.md): a CSV that is only
// ever appended to, one row per vote, each row on disk (fsync) before the
// session goes on. A failed write keeps the vote and is retried.
#include <sys/types.h>

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "lfview/study/vote_row.hpp"

namespace lf {

// ISO 8601 UTC with milliseconds: "2026-12-15T10:20:30.123Z".
std::string format_utc(int64_t unix_ms);

// The rows of a votes file's text, header checked. A bad row throws InputError
// "SOURCE:LINE: reason"; with `problems` given, bad rows are skipped instead and
// their messages collected there (a bad header always throws).
std::vector<VoteRow> parse_votes(const std::string& text, const std::string& source,
                                 std::vector<std::string>* problems = nullptr);
// Reads and parses a votes file.
std::vector<VoteRow> read_votes_file(const std::string& path,
                                     std::vector<std::string>* problems = nullptr);

// Where the kiosk saves votes.
class VoteSink {
 public:
  virtual ~VoteSink() = default;
  // Starts saving `row`; true once it is durably on disk. On false the row is
  // kept (pending() is true) and retry() carries on where the write stopped.
  virtual bool save(const VoteRow& row) = 0;
  virtual bool retry() = 0;
  virtual bool pending() const = 0;
  virtual const std::string& error() const = 0;  // why the last attempt failed
};

// The system calls a votes file makes while saving, replaceable by tests to
// inject failures (short writes, ENOSPC, EIO from fsync).
class FileSystemCalls {
 public:
  virtual ~FileSystemCalls() = default;
  virtual ssize_t write(int fd, const void* data, size_t size);
  virtual int fsync(int fd);
  virtual int ftruncate(int fd, off_t length);
};

// The length of `text` up to and including its last line break: what is left
// of a votes file once a torn tail (a row or header a write did not finish)
// is cut off. Rows hold no line breaks, so every complete one ends in '\n'.
size_t complete_length(const std::string& text);

class VotesFile final : public VoteSink {
 public:
  // Opens PATH for appending, creating it with the header when it is missing
  // or empty, takes an exclusive lock (one kiosk per file) and reads the rows
  // already there. A torn tail (the partial row or header of a write that did
  // not finish: never an acknowledged vote) is repaired: its bytes are kept in
  // PATH.torn-TIME beside it and cut off, and repair_note() says so. Throws
  // InputError naming the file and the reason: cannot be created or written,
  // in use, wrong header, a malformed row.
  explicit VotesFile(const std::string& path, std::shared_ptr<FileSystemCalls> calls = nullptr);
  ~VotesFile() override;
  VotesFile(const VotesFile&) = delete;
  VotesFile& operator=(const VotesFile&) = delete;

  const std::string& path() const { return path_; }
  const std::vector<VoteRow>& rows() const { return rows_; }  // read + saved

  bool save(const VoteRow& row) override;
  bool retry() override;
  bool pending() const override { return !pending_text_.empty(); }
  const std::string& error() const override { return error_; }
  const std::string& pending_text() const { return pending_text_; }  // the unsaved row
  // True when the file ends at its last saved row (a failed write was cut back).
  bool ends_clean() const { return !dirty_; }
  // What opening repaired, for the terminal ("" when nothing was torn).
  const std::string& repair_note() const { return repair_note_; }

 private:
  bool flush_pending();
  void repair_torn_tail(const std::string& text, size_t keep);

  std::string path_;
  std::shared_ptr<FileSystemCalls> calls_;
  int fd_ = -1;
  std::vector<VoteRow> rows_;
  VoteRow pending_row_;
  std::string pending_text_;
  bool pending_is_row_ = false;  // false while the header is being written
  off_t saved_size_ = 0;         // the file's length up to its last saved row
  bool dirty_ = false;           // bytes beyond saved_size_ may be in the file
  std::string error_, repair_note_;
};

}  // namespace lf
