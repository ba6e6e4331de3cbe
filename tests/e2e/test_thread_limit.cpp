// LFVIEW_THREADS caps oneTBB's threads (the ThreadSanitizer run sets it to 1).
#include <doctest/doctest.h>
#include <tbb/global_control.h>

#include <cstdlib>
#include <string>
#include <vector>

#include "lfview/util/error.hpp"
#include "lfview/util/thread_limit.hpp"
#include "support/run_command.hpp"

namespace {

// Sets LFVIEW_THREADS for one scope and puts the old value back.
struct ThreadsVariable {
  std::string old;
  bool had;
  explicit ThreadsVariable(const char* value) {
    const char* v = std::getenv("LFVIEW_THREADS");
    had = v != nullptr;
    if (had) old = v;
    setenv("LFVIEW_THREADS", value, 1);
  }
  ~ThreadsVariable() {
    if (had)
      setenv("LFVIEW_THREADS", old.c_str(), 1);
    else
      unsetenv("LFVIEW_THREADS");
  }
};

}  // namespace

TEST_CASE("thread limit: LFVIEW_THREADS=N holds TBB to N threads while the limit lives") {
  const size_t before =
      tbb::global_control::active_value(tbb::global_control::max_allowed_parallelism);
  {
    ThreadsVariable v("1");
    const auto limit = lf::thread_limit_from_environment();
    REQUIRE(limit);
    CHECK(tbb::global_control::active_value(tbb::global_control::max_allowed_parallelism) == 1);
  }
  CHECK(tbb::global_control::active_value(tbb::global_control::max_allowed_parallelism) == before);
  ThreadsVariable empty("");
  CHECK_FALSE(lf::thread_limit_from_environment());
}

TEST_CASE("thread limit: a bad LFVIEW_THREADS is one line naming it, exit 2") {
  for (const char* bad : {"0", "-1", "x", "2x", "99999"}) {
    ThreadsVariable v(bad);
    CHECK_THROWS_AS(lf::thread_limit_from_environment(), lf::InputError);
    const lftest::CommandResult r = lftest::run_lfview({"info", "demo"});
    CHECK(r.exit_code == 2);
    CHECK(r.err.find("LFVIEW_THREADS") != std::string::npos);
    CHECK(r.err.find("1..4096") != std::string::npos);
  }
}

TEST_CASE("thread limit: --threads N on the root and on every command, the same output") {
  const std::string dir = lftest::scratch_dir("threads_option");
  for (const std::vector<std::string>& args :
       {std::vector<std::string>{"--threads", "1", "render", "demo", "--algo", "db", "-o",
                                 dir + "/one.png"},
        {"render", "demo", "--algo", "db", "--threads", "2", "-o", dir + "/two.png"}}) {
    const lftest::CommandResult r = lftest::run_lfview(args);
    CHECK(r.exit_code == 0);
  }
  CHECK(lftest::read_text(dir + "/one.png") == lftest::read_text(dir + "/two.png"));
  CHECK(lftest::run_lfview({"info", "demo", "--threads", "3"}).exit_code == 0);
  {
    const auto limit = lf::thread_limit(1);
    CHECK(tbb::global_control::active_value(tbb::global_control::max_allowed_parallelism) == 1);
  }
  for (const char* bad : {"0", "x", "99999"}) {
    const lftest::CommandResult r =
        lftest::run_lfview_expecting_one_line_error({"info", "demo", "--threads", bad});
    CHECK(r.err.find("--threads") != std::string::npos);
  }
}
