// A viewer script (`lfview shot --do`, `view --do`, --script FILE).
#include <cstddef>
#include <cstdint>
#include <string>

#include "fuzz_guard.hpp"
#include "viewer/viewer_script.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  lffuzz::expect_only_input_errors([&] { (void)lfapp::parse_script(text, "fuzz.script"); });
  return 0;
}
