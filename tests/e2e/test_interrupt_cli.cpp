// Interrupted, lfview leaves nothing partial: `lfview synth` killed by SIGTERM
// or SIGINT while it writes leaves neither a temporary nor part of its set of
// five files (the set is complete or absent).
#include <doctest/doctest.h>
#include <signal.h>
#include <sys/wait.h>

#include <algorithm>
#include <filesystem>

#include "support/spawn.hpp"

namespace fs = std::filesystem;

namespace {

bool has_temporary(const std::string& dir) {
  for (const auto& n : lftest::names_in(dir))
    if (n.find(".tmp-") != std::string::npos) return true;
  return false;
}

}  // namespace

TEST_CASE("interrupted: synth stopped while writing leaves no temporary and no partial set") {
  for (int sig : {SIGTERM, SIGINT}) {
    INFO("signal " << sig);
    const std::string dir = lftest::scratch_dir("interrupt-synth-" + std::to_string(sig));
    const std::string out = dir + "/out";
    fs::create_directories(out);
    // The thesis's grid: a 3.5-megapixel lenslet image, seconds of encoding.
    const lftest::Spawned s = lftest::spawn_lfview(
        {"synth", "plane", "--mi", "37", "--grid", "72x96", "-o", out + "/big.png"});
    // The event: its first temporary is in the folder, so it is writing.
    REQUIRE(lftest::wait_until(s, [&] { return has_temporary(out); }));
    const int status = lftest::kill_and_reap(s, sig);
    CHECK_FALSE(has_temporary(out));
    const auto left = lftest::names_in(out);
    if (WIFSIGNALED(status)) {
      CHECK(WTERMSIG(status) == sig);
      CHECK(left.empty());  // nothing was published
    } else {
      // The signal came after the set was published: then all of it is there.
      MESSAGE("the signal arrived after synth had finished");
      CHECK(left == std::vector<std::string>{"big-gt.png", "big-k.csv", "big-textured.csv",
                                             "big.json", "big.png"});
    }
  }
}
