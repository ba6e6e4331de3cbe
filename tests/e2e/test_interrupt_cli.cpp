// Interrupted, lfview leaves nothing partial: `lfview synth` or `lfview batch`
// killed by SIGTERM or SIGINT while it writes leaves neither a temporary nor
// part of its set of files (the set is complete or absent).
#include <doctest/doctest.h>
#include <signal.h>
#include <sys/wait.h>

#include <algorithm>
#include <filesystem>

#include "support/run_command.hpp"
#include "support/spawn.hpp"

namespace fs = std::filesystem;

namespace {

std::vector<std::string> names_in(const std::string& dir) {
  std::vector<std::string> out;
  for (const auto& e : fs::directory_iterator(dir)) out.push_back(e.path().filename().string());
  std::sort(out.begin(), out.end());
  return out;
}

bool has_temporary(const std::string& dir) {
  for (const auto& n : names_in(dir))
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
    const auto left = names_in(out);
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

namespace {

// Staged images of a running batch: files in images/.staging.tmp-*/.
bool has_staged_image(const std::string& images) {
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(images, ec))
    if (e.path().filename().string().rfind(".staging.tmp-", 0) == 0)
      for (const auto& f : fs::directory_iterator(e.path(), ec))
        if (f.path().extension() == ".png") return true;
  return false;
}

}  // namespace

TEST_CASE("interrupted: batch stopped with images staged publishes none of them") {
  for (int sig : {SIGTERM, SIGINT}) {
    INFO("signal " << sig);
    const std::string dir = lftest::scratch_dir("interrupt-batch-" + std::to_string(sig));
    // Twelve images of a demo at the thesis's grid, one at a time: seconds.
    std::string images;
    for (int ps = 3; ps <= 25; ps += 2)
      images += std::string(images.empty() ? "" : ", ") +
                "{ \"content\": \"demo\", \"algorithm\": \"ssp\", \"ps\": " + std::to_string(ps) +
                " }";
    lftest::write_text(dir + "/plan.json",
                       R"({ "lfview_plan": 1, "name": "big", "seed": 1, "image_height": 200,
                            "contents": { "demo": { "demo": { "mi": 37, "rows": 72, "cols": 96 } } },
                            "tests": [ { "id": "t", "rule": "combinations", "images": [ )" +
                           images + R"( ] } ], "versions": 1 })");
    const std::string out = dir + "/out";
    const lftest::Spawned s =
        lftest::spawn_lfview({"batch", dir + "/plan.json", "-o", out, "--jobs", "1", "-q"});
    // The event: a finished image is staged, so the run is half way.
    REQUIRE(lftest::wait_until(s, [&] { return has_staged_image(out + "/images"); }));
    const int status = lftest::kill_and_reap(s, sig);
    if (WIFSIGNALED(status)) {
      CHECK(WTERMSIG(status) == sig);
      CHECK(names_in(out) == std::vector<std::string>{"images"});
      CHECK(names_in(out + "/images").empty());  // no staged image, no temporary
    } else {
      MESSAGE("the signal arrived after batch had finished");
      CHECK(names_in(out + "/images").size() == 12);
      CHECK(fs::exists(out + "/session.json"));
    }
  }
}
