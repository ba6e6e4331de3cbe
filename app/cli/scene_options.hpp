#pragma once
// The synthetic scene's options that `synth` and `bench` share: --mi P|PxQ,
// --grid ROWSxCOLS, --noise and --vignetting, each with one parser and the
// range lf::synth::validate() checks. The commands differ only in the
// defaults their help states.
#include <CLI/CLI.hpp>
#include <string>

#include "lfview/synth/synth.hpp"

namespace lfapp {

struct SceneOptions {
  std::string mi, grid;                // empty: not given
  double noise = -1, vignetting = -1;  // < 0: not given
};

struct SceneOptionDefaults {
  std::string whose;                           // "of the presets"
  std::string mi, grid, noise_and_vignetting;  // what the help says when not given
};

void add_scene_options(CLI::App* cmd, SceneOptions& o, const SceneOptionDefaults& defaults);

// "72x96" -> rows 72, cols 96; lf::InputError "--grid 'TEXT': expected
// ROWSxCOLS, integers 1..100000 (e.g. 72x96)".
void parse_grid(const std::string& text, int& rows, int& cols);

// --mi and --grid into a preset's size, where given; *pitch_y gets the Q of
// PxQ (P when square, 0 when --mi is not given).
void apply_scene_size(const SceneOptions& o, lf::synth::PresetSize& size, double* pitch_y);

// --noise and --vignetting into a scene, where given.
void apply_scene_realism(const SceneOptions& o, lf::synth::Scene& scene);

}  // namespace lfapp
