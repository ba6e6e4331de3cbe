// A plan file, as `lfview batch` reads it.
#include <cstddef>
#include <cstdint>
#include <string>

#include "fuzz_guard.hpp"
#include "lfview/study/plan.hpp"
#include "lfview/util/json_reader.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  // Through the project's one strict JSON reader, as load_plan() reads a file.
  lffuzz::expect_only_input_errors([&] {
    (void)lf::parse_plan(lf::parse_json(text, "fuzz.json"), "fuzz.json", "/nonexistent");
  });
  return 0;
}
