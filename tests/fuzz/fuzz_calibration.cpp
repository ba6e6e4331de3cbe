// Camera files of every kind --camera FILE reads: lfview's JSON, Raytrix XML
// (RayCalibData) and TLCT calib.cfg in both layouts, told apart by content.
#include <cstddef>
#include <cstdint>
#include <string>

#include "fuzz_guard.hpp"
#include "lfview/render/calibration_file.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  // The image size half the inputs need (Raytrix measures from its centre),
  // and none for the other half: both must give a camera or one InputError.
  const lf::ImageSizeSource image = [] { return lf::ImageSize{1200, 900}; };
  lffuzz::expect_only_input_errors(
      [&] { (void)lf::read_camera_text(text, "fuzz", size % 2 ? image : nullptr); });
  return 0;
}
