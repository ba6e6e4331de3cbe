// Image decoding from memory: every format lfview reads (the name ends in .tga
// so that TGA, which has no magic bytes, is reachable too).
// A small pixel limit (64 x 64) makes the fuzzer test parsing, not
// allocation, and keeps an execution short: every seed is at most 20 x 20.
#include <cstddef>
#include <cstdint>

#include "fuzz_guard.hpp"
#include "lfview/image/image_io.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  lf::LoadOptions options;
  options.max_pixels = 1 << 12;
  lffuzz::expect_only_input_errors(
      [&] { (void)lf::decode_image(data, size, options, "fuzz.tga"); });
  return 0;
}
