// A kiosk script (`lfview vote --script FILE`).
#include <cstddef>
#include <cstdint>
#include <string>

#include "fuzz_guard.hpp"
#include "vote/vote_script.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  lffuzz::expect_only_input_errors([&] { (void)lfapp::vote::parse_script(text, "fuzz.script"); });
  return 0;
}
