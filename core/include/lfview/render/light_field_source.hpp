#pragma once
// One opener of light fields for every command and the viewer: a file (or the
// embedded demo) with its camera, which comes from, in this order, the
// light field's own camera file NAME.camera.json beside the image (picked up
// when present) or the --camera FILE given instead (lfview's JSON, a Raytrix
// XML or a TLCT calib.cfg, by content), then the --layout, --stagger,
// --shifted, --mi, --offset, --rotation and --flip values given over it.
#include <optional>
#include <string>

#include "lfview/render/camera.hpp"
#include "lfview/synth/demo.hpp"

namespace lf {

struct LightFieldSource {
  std::string path;          // a file, or "demo"
  std::string camera_file;   // --camera FILE; empty: PATH's NAME.camera.json when it exists
  std::string pitch;         // --mi text ("74.56x74.47"); empty: the camera file's
  std::string origin;        // --offset text ("1.25,71"); empty: the camera file's (or 0,0)
  std::optional<bool> flip;  // --flip / --no-flip; empty: the camera file's (or off)
  // --layout, --stagger, --shifted, --rotation texts; empty: the camera file's
  // (or rectangular, rows, odd, 0).
  std::string layout, stagger, shifted, rotation;
  DemoSize demo_size;
  unsigned long long max_pixels = 1ull << 28;
};

// The camera the source describes, without decoding the image; throws
// InputError when a file has no pitch anywhere or a value is invalid.
Camera source_camera(const LightFieldSource& source);

// Loads the file (or builds the demo) with its camera; throws InputError.
LightField open_light_field(const LightFieldSource& source);

// The same image under another camera (the viewer's live camera edits).
LightField with_camera(LightField lf, const Camera& camera);

}  // namespace lf
