// A synthetic scene file (`lfview synth --scene`) and the sidecar it writes.
#include <cstddef>
#include <cstdint>
#include <string>

#include "fuzz_guard.hpp"
#include "lfview/synth/scene_json.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  lffuzz::expect_only_input_errors([&] { (void)lf::synth::parse_scene(text, "fuzz.json"); });
  return 0;
}
