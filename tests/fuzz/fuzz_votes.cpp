// The votes CSV, both as the kiosk reads it back on resume and as `lfview analyze` reads it.
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "fuzz_guard.hpp"
#include "lfview/analysis/votes.hpp"
#include "lfview/study/votes_file.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  lffuzz::expect_only_input_errors([&] { (void)lf::parse_votes(text, "votes.csv"); });
  lffuzz::expect_only_input_errors([&] {
    std::vector<std::string> problems;
    (void)lf::parse_votes(text, "votes.csv", &problems);
  });
  lffuzz::expect_only_input_errors([&] {
    lf::analysis::VoteTable table;
    lf::analysis::parse_votes_text(text, "votes.csv", table);
  });
  return 0;
}
