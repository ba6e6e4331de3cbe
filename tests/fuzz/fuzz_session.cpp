// A session file (docs: README "vote"), as `lfview vote` and `analyze --session` read it.
#include <cstddef>
#include <cstdint>
#include <nlohmann/json.hpp>
#include <string>

#include "fuzz_guard.hpp"
#include "lfview/study/session.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const nlohmann::json doc = nlohmann::json::parse(data, data + size, nullptr, false);
  if (doc.is_discarded()) return 0;  // the JSON library's own syntax errors
  lffuzz::expect_only_input_errors(
      [&] { (void)lf::parse_session(doc, "fuzz.json", "/nonexistent"); });
  return 0;
}
