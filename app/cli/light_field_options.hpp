#pragma once
// The options every command that reads a light field shares:
// FILE (or 'demo'), --mi, --offset, --pov, --flip, --max-pixels.
#include <CLI/CLI.hpp>
#include <string>
#include <vector>

#include "lfview/render/geometry.hpp"

namespace lfapp {

struct LightFieldOptions {
  std::string file;
  std::string mi;              // "74", "74.5" or "74.56x74.47"; required unless FILE is demo
  std::vector<double> offset;  // grid origin x,y
  std::vector<int> pov;        // PoV offsets row,col
  bool flip = false;
  unsigned long long max_pixels = 1ull << 28;
};

// Adds FILE and the grid options; `with_view` adds --pov and --flip as well.
void add_light_field_options(CLI::App* cmd, LightFieldOptions& o, bool with_view = true);

// Loads the file (or the demo) and resolves its grid; throws lf::InputError.
lf::LightField open_light_field(const LightFieldOptions& o);
lf::ViewParams view_params(const LightFieldOptions& o);

// Parses "P" or "PxQ" (pitch in pixels, maybe fractional); throws lf::InputError.
void parse_pitch(const std::string& text, double& px, double& py);

}  // namespace lfapp
