// Outputs appear whole or not at all: a group of files is published together,
// and an interrupting signal removes every temporary before it ends the
// process as it would have.
#include <doctest/doctest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <filesystem>

#include "lfview/image/image_io.hpp"
#include "lfview/util/atomic_file.hpp"
#include "lfview/util/error.hpp"
#include "support/run_command.hpp"

namespace fs = std::filesystem;

namespace {}  // namespace

TEST_CASE("publish group: files committed in a group appear together on publish()") {
  const std::string dir = lftest::scratch_dir("publish-group");
  {
    lf::PublishGroup group;
    lf::save_text_atomically(dir + "/a.txt", "a");
    lf::save_text_atomically(dir + "/b.txt", "b");
    const auto staged = lftest::names_in(dir);  // only the two hidden temporaries
    REQUIRE(staged.size() == 2);
    for (const auto& n : staged) CHECK(n.find(".tmp-") != std::string::npos);
    group.publish();
  }
  CHECK(lftest::names_in(dir) == std::vector<std::string>{"a.txt", "b.txt"});
  {
    // A helper program's output (gnuplot's chart) joins the group too.
    lf::PublishGroup group;
    lf::PrivateTempDir helper(dir + "/chart.png");
    lftest::write_text(helper.file(), "png");
    helper.publish();
    CHECK_FALSE(fs::exists(dir + "/chart.png"));
    group.publish();
  }
  CHECK(lftest::read_text(dir + "/chart.png") == "png");
  CHECK(lftest::names_in(dir) == std::vector<std::string>{"a.txt", "b.txt", "chart.png"});
  CHECK(lftest::read_text(dir + "/b.txt") == "b");
  // Outside a group a commit renames at once, as before.
  lf::save_text_atomically(dir + "/c.txt", "c");
  CHECK(lftest::read_text(dir + "/c.txt") == "c");
}

TEST_CASE("publish group: a group left unpublished (an error midway) leaves nothing") {
  const std::string dir = lftest::scratch_dir("publish-abandoned");
  try {
    lf::PublishGroup group;
    lf::save_text_atomically(dir + "/a.txt", "a");
    lf::save_text_atomically(dir + "/no/such/folder/b.txt", "b");  // throws
    group.publish();
    FAIL("no error");
  } catch (const lf::InputError&) {
  }
  CHECK(lftest::names_in(dir).empty());
}

TEST_CASE(
    "interrupted: SIGTERM or SIGINT during a write removes the temporaries, then ends as before") {
  for (int sig : {SIGTERM, SIGINT, SIGHUP}) {
    const std::string dir = lftest::scratch_dir("interrupt-" + std::to_string(sig));
    const pid_t child = fork();
    REQUIRE(child >= 0);
    if (child == 0) {
      lf::remove_temporaries_on_interrupt();  // as lfview's main() does
      lf::AtomicFile kept(dir + "/staged.txt");
      {
        lf::PublishGroup group;  // one staged in a group, one open
        lf::save_text_atomically(dir + "/grouped.txt", "g");
        lf::AtomicFile open(dir + "/open.txt");
        std::fputs("partial", open.get());
        std::fflush(open.get());
        lf::PrivateTempDir helper(dir + "/chart.png");  // a helper program's folder
        std::FILE* by_helper = std::fopen(helper.file().c_str(), "wb");
        std::fputs("partial", by_helper);
        std::fclose(by_helper);
        raise(sig);
      }
      _exit(0);  // not reached
    }
    int status = 0;
    REQUIRE(waitpid(child, &status, 0) == child);
    INFO("signal " << sig);
    CHECK(WIFSIGNALED(status));
    CHECK(WTERMSIG(status) == sig);
    CHECK(lftest::names_in(dir).empty());
  }
}
