#pragma once
// The options every command that reads a light field shares: FILE (or
// 'demo') and its camera: --camera, --mi, --offset, --flip/--no-flip, over
// the camera file NAME.camera.json beside the image; and --max-pixels.
#include <CLI/CLI.hpp>
#include <string>

#include "lfview/render/light_field_source.hpp"

namespace lfapp {

struct LightFieldOptions {
  lf::LightFieldSource source;
  bool flip = false, no_flip = false;
};

// Adds FILE and the camera options.
void add_light_field_options(CLI::App* cmd, LightFieldOptions& o);
// The camera options alone (the viewer's, for every FILE it lists).
void add_camera_options(CLI::App* cmd, LightFieldOptions& o, const std::string& whose);

// The source the options describe (their --flip/--no-flip resolved).
lf::LightFieldSource light_field_source(const LightFieldOptions& o);
// Loads the file (or the demo) with its camera; throws lf::InputError.
lf::LightField open_light_field(const LightFieldOptions& o);

}  // namespace lfapp
