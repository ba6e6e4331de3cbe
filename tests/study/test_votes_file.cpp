// The votes file: exact CSV, append-only, checked when opened, and a failed
// write that keeps the vote and finishes it on retry without doubling it.
#include <doctest/doctest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "lfview/study/votes_file.hpp"
#include "lfview/util/csv.hpp"
#include "lfview/util/error.hpp"
#include "support/run_command.hpp"
#include "support/skip.hpp"

namespace {

std::string slurp(const std::string& path) {
  return lftest::read_text(path);
}

lf::VoteRow row(int n, int score) {
  std::string pair = "p";
  pair += std::to_string(n);  // not "p" + ...: GCC 12's -Wrestrict false positive
  return {"P001",  "s",   1,    std::to_string(n),         pair, "XY", "a.png",
          "b.png", score, 1234, "2000-01-01T00:00:01.234Z"};
}

const std::string kHeader = std::string(lf::kVotesHeader) + "\n";

// Fails the next `fail_writes` writes (after letting `short_bytes` through on
// the first of them), and the next `fail_syncs` fsyncs.
class FaultyCalls : public lf::FileSystemCalls {
 public:
  int fail_writes = 0, fail_syncs = 0, fail_truncates = 0;
  size_t short_bytes = 0;
  int writes = 0, syncs = 0;
  ssize_t write(int fd, const void* data, size_t size) override {
    ++writes;
    if (short_bytes > 0) {
      const size_t n = std::min(short_bytes, size);
      short_bytes = 0;
      return lf::FileSystemCalls::write(fd, data, n);
    }
    if (fail_writes > 0) {
      --fail_writes;
      errno = ENOSPC;
      return -1;
    }
    return lf::FileSystemCalls::write(fd, data, size);
  }
  int fsync(int fd) override {
    ++syncs;
    if (fail_syncs > 0) {
      --fail_syncs;
      errno = EIO;
      return -1;
    }
    return lf::FileSystemCalls::fsync(fd);
  }
  int ftruncate(int fd, off_t length) override {
    if (fail_truncates > 0) {
      --fail_truncates;
      errno = EIO;
      return -1;
    }
    return lf::FileSystemCalls::ftruncate(fd, length);
  }
};

// The files PATH.torn-* beside a votes file.
std::vector<std::string> torn_files(const std::string& path) {
  std::vector<std::string> out;
  const std::filesystem::path p(path);
  for (const auto& e : std::filesystem::directory_iterator(p.parent_path()))
    if (e.path().filename().string().rfind(p.filename().string() + ".torn-", 0) == 0)
      out.push_back(e.path().string());
  return out;
}

}  // namespace

TEST_CASE("votes file: the exact header and row format") {
  CHECK(std::string(lf::kVotesHeader) ==
        "participant,session,version,trial,pair_id,order,left,right,score,rt_ms,time_utc");
  CHECK(lf::format_vote_row(row(3, -2)) ==
        "P001,s,1,3,p3,XY,a.png,b.png,-2,1234,2000-01-01T00:00:01.234Z\n");
  CHECK(lf::format_utc(0) == "1970-01-01T00:00:00.000Z");
  CHECK(lf::format_utc(1781519430123) == "2026-06-15T10:30:30.123Z");
}

TEST_CASE("votes file: a new file gets the header, rows are appended and read back") {
  const std::string dir = lftest::scratch_dir("votes-new");
  const std::string path = dir + "/v.csv";
  {
    lf::VotesFile f(path);
    CHECK(slurp(path) == kHeader);
    CHECK(f.save(row(1, 3)));
    CHECK(f.save(row(2, -3)));
    CHECK(f.rows().size() == 2);
  }
  CHECK(slurp(path) == kHeader + lf::format_vote_row(row(1, 3)) + lf::format_vote_row(row(2, -3)));
  lf::VotesFile again(path);  // reopening keeps everything and reads it
  REQUIRE(again.rows().size() == 2);
  CHECK(again.rows()[1].score == -3);
  CHECK(again.rows()[1].line == 3);
  CHECK(again.save(row(3, 0)));
  CHECK(lf::read_votes_file(path).size() == 3);
}

TEST_CASE(
    "votes file: an empty existing file gets the header, a foreign or damaged file is refused") {
  const std::string dir = lftest::scratch_dir("votes-check");
  std::ofstream(dir + "/empty.csv").close();
  lf::VotesFile{dir + "/empty.csv"};
  CHECK(slurp(dir + "/empty.csv") == kHeader);

  struct Case {
    std::string text, expected;
  };
  const Case cases[] = {
      {"a,b,c\n1,2,3\n", "bad.csv:1: the header is 'a,b,c', expected 'participant,session,"},
      {kHeader + "P1,s,1,1,p1,XY,a,b,2,10,t\nP1,s,1,2,p2,XY,a,b,2,10\n",
       "bad.csv:3: 10 columns, expected 11"},
      {kHeader + "P1,s,1,1,p1,ZZ,a,b,2,10,t\n", "bad.csv:2: order 'ZZ' is not XY or YX"},
      {kHeader + "P1,s,1,1,p1,XY,a,b,4,10,t\n", "bad.csv:2: score '4' is not an integer in -3..3"},
      {kHeader + "P1,s,x,1,p1,XY,a,b,1,10,t\n", "bad.csv:2: version 'x' is not a number >= 1"},
      {kHeader + "P1,s,1,1,p1,XY,\"a,b,1,10,t\n", "bad.csv:2: a quoted field is never closed"},
  };
  for (const auto& c : cases) {
    const std::string path = dir + "/bad.csv";
    std::ofstream(path, std::ios::binary) << c.text;
    std::string message;
    try {
      lf::VotesFile f(path);
    } catch (const lf::InputError& e) {
      message = e.what();
    }
    INFO("got: " << message);
    CHECK(message.find(c.expected) != std::string::npos);
    CHECK(slurp(path) == c.text);  // never modified
  }
  CHECK_THROWS_WITH_AS(
      lf::VotesFile{dir + "/no/such/dir/v.csv"},
      doctest::Contains(
          ("cannot open votes file '" + dir + "/no/such/dir/v.csv' for appending").c_str()),
      lf::InputError);
  CHECK_THROWS_WITH_AS(lf::VotesFile{dir}, doctest::Contains("for appending: Is a directory"),
                       lf::InputError);
}

TEST_CASE("votes file: a read-only file is refused before anything is written") {
  if (geteuid() == 0) {
    LFTEST_SKIP(
        "running as root: file permissions do not apply (the fsize-limit test covers real "
        "failures)");
  }
  const std::string dir = lftest::scratch_dir("votes-ro");
  std::ofstream(dir + "/v.csv") << kHeader;
  chmod((dir + "/v.csv").c_str(), 0444);
  CHECK_THROWS_WITH_AS(lf::VotesFile{dir + "/v.csv"}, doctest::Contains("Permission denied"),
                       lf::InputError);
}

TEST_CASE("votes file: one kiosk per file") {
  const std::string path = lftest::scratch_dir("votes-lock") + "/v.csv";
  lf::VotesFile first(path);
  CHECK_THROWS_WITH_AS(lf::VotesFile{path}, doctest::Contains("is in use by another lfview vote"),
                       lf::InputError);
}

TEST_CASE("votes file: lenient reading collects bad rows with their lines") {
  std::vector<std::string> problems;
  const auto rows = lf::parse_votes(kHeader +
                                        "P1,s,1,1,p1,XY,a,b,2,10,t\nP1,s,1,2,p2,XY,a,b,9,10,t\n"
                                        "\"P,2\",s,1,3,p3,YX,\"a \"\"q\"\"\",b,-1,10,t\n",
                                    "v.csv", &problems);
  REQUIRE(rows.size() == 2);
  CHECK(rows[1].participant == "P,2");
  CHECK(rows[1].left == "a \"q\"");
  REQUIRE(problems.size() == 1);
  CHECK(problems[0] == "v.csv:3: score '9' is not an integer in -3..3");
}

TEST_CASE("votes file: a failed write keeps the vote, retrying saves it exactly once") {
  const std::string path = lftest::scratch_dir("votes-fail") + "/v.csv";
  auto calls = std::make_shared<FaultyCalls>();
  lf::VotesFile f(path, calls);
  REQUIRE(f.save(row(1, 1)));

  SUBCASE("ENOSPC, then space again") {
    calls->fail_writes = 2;
    CHECK_FALSE(f.save(row(2, 2)));
    CHECK(f.pending());
    CHECK(f.error() == "No space left on device");
    CHECK_FALSE(f.retry());
    CHECK(f.retry());
  }
  SUBCASE("a short write, then a full disk: cut back at once, the whole row written on retry") {
    calls->short_bytes = 7;
    calls->fail_writes = 1;
    CHECK_FALSE(f.save(row(2, 2)));
    // No partial row is left for a kill or a quit on the "save failed" screen.
    CHECK(slurp(path) == kHeader + lf::format_vote_row(row(1, 1)));
    CHECK(f.ends_clean());
    CHECK(f.retry());
  }
  SUBCASE("a failed cut-back is done before the retry writes anything") {
    calls->short_bytes = 7;
    calls->fail_writes = 1;
    calls->fail_truncates = 1;
    CHECK_FALSE(f.save(row(2, 2)));
    CHECK(slurp(path).size() == kHeader.size() + lf::format_vote_row(row(1, 1)).size() + 7);
    CHECK_FALSE(f.ends_clean());
    CHECK(f.retry());  // truncates first, then writes the whole row once
  }
  SUBCASE("fsync fails: the row is not counted as saved, and is written anew on retry") {
    calls->fail_syncs = 1;
    CHECK_FALSE(f.save(row(2, 2)));
    CHECK(f.error() == "cannot flush to disk: Input/output error");
    CHECK(f.rows().size() == 1);
    CHECK(slurp(path) == kHeader + lf::format_vote_row(row(1, 1)));
    CHECK(f.retry());
  }
  CHECK_FALSE(f.pending());
  CHECK(f.rows().size() == 2);
  CHECK(slurp(path) == kHeader + lf::format_vote_row(row(1, 1)) + lf::format_vote_row(row(2, 2)));
}

TEST_CASE("votes file: a torn tail is repaired on start, its bytes kept beside the file") {
  const std::string dir = lftest::scratch_dir("votes-torn");
  const std::string path = dir + "/v.csv";
  const std::string saved = kHeader + lf::format_vote_row(row(1, 1));
  struct Case {
    std::string text, kept_from, note;
  };
  const Case cases[] = {
      // A full disk: 8 of 11 columns, no line break.
      {saved + "P001,s,1,2,p2,XY,a.png,b.png", saved, "its last row was cut short"},
      // Every byte but the line break: still not a saved vote.
      {saved + lf::format_vote_row(row(2, 2)).substr(0, 40), saved, "its last row was cut short"},
      // A header cut short by a file-size limit.
      {kHeader.substr(0, 30), "", "its header was cut short"},
  };
  for (const Case& c : cases) {
    for (const auto& f : torn_files(path)) std::filesystem::remove(f);
    lftest::write_text(path, c.text);
    INFO(c.text);
    lf::VotesFile f(path);
    CHECK(f.repair_note().find(c.note) != std::string::npos);
    const auto kept = torn_files(path);
    REQUIRE(kept.size() == 1);
    CHECK(slurp(kept[0]) == c.text.substr(c.kept_from.size()));
    CHECK(f.repair_note().find("kept in " + kept[0]) != std::string::npos);
    const std::string repaired = c.kept_from.empty() ? kHeader : c.kept_from;
    CHECK(slurp(path) == repaired);
    CHECK(f.rows().size() == (c.kept_from.empty() ? 0u : 1u));
    CHECK(f.save(row(2, 2)));  // the session goes on
    CHECK(slurp(path) == repaired + lf::format_vote_row(row(2, 2)));
  }
  // A clean file is left as it is, with no note.
  for (const auto& f : torn_files(path)) std::filesystem::remove(f);
  lftest::write_text(path, saved);
  lf::VotesFile clean(path);
  CHECK(clean.repair_note().empty());
  CHECK(torn_files(path).empty());
}

TEST_CASE("csv: quoting round-trips") {
  for (std::string s : {"plain", "a,b", "say \"hi\"", "two\nlines", ""}) {
    const auto recs = lf::parse_csv(lf::csv_field(s) + ",x\n", "t");
    REQUIRE(recs.size() == 1);
    CHECK(recs[0].fields == std::vector<std::string>{s, "x"});
  }
  const auto recs = lf::parse_csv("a\r\n\"b\nc\",d\ne", "t");
  REQUIRE(recs.size() == 3);
  CHECK(recs[0].fields[0] == "a");
  CHECK(recs[1].line == 2);
  CHECK(recs[2].line == 4);
}
