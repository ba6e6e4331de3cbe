// Image decoding from memory (PNG, JPEG, BMP, TGA: whatever decode_image takes).
// A small pixel limit makes the fuzzer test parsing, not allocation.
#include <cstddef>
#include <cstdint>
#include <vector>

#include "fuzz_guard.hpp"
#include "lfview/image/image_io.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::vector<unsigned char> bytes(data, data + size);
  lf::LoadOptions options;
  options.max_pixels = 1 << 16;
  lffuzz::expect_only_input_errors([&] { (void)lf::decode_image(bytes, "fuzz.img", options); });
  return 0;
}
