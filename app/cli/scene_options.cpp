#include "cli/scene_options.hpp"

#include "cli/number_options.hpp"
#include "lfview/render/camera.hpp"
#include "lfview/util/error.hpp"
#include "lfview/util/numbers.hpp"

namespace lfapp {

void add_scene_options(CLI::App* cmd, SceneOptions& o, const SceneOptionDefaults& d) {
  cmd->add_option("--mi", o.mi,
                  "Micro-image pitch " + d.whose +
                      " in pixels, P or PxQ; preset patch sizes "
                      "scale with it. Default " +
                      d.mi + ".")
      ->type_name("P|PxQ");
  cmd->add_option("--grid", o.grid,
                  "Micro-image grid " + d.whose + ", ROWSxCOLS (72x96 is the thesis's). Default " +
                      d.grid + ".")
      ->type_name("ROWSxCOLS");
  number_in(cmd->add_option("--noise", o.noise,
                            "Gaussian sensor noise " + d.whose +
                                ", standard deviation in 8-bit steps. Default " +
                                d.noise_and_vignetting + "."),
            {0, lf::synth::kMaxNoise});
  number_in(cmd->add_option("--vignetting", o.vignetting,
                            "Vignetting strength 0..1 " + d.whose +
                                ": cos^4 falloff to black at min(w, h)/2 from the MI centre. "
                                "Default " +
                                d.noise_and_vignetting + "."),
            {0, lf::synth::kMaxVignetting});
}

void parse_grid(const std::string& text, int& rows, int& cols) {
  const size_t x = text.find_first_of("xX");
  const int max = lf::synth::kMaxGridSide;
  try {
    if (x == std::string::npos) throw lf::InputError("");
    rows = int(lf::parse_integer("--grid", text.substr(0, x), 1, max));
    cols = int(lf::parse_integer("--grid", text.substr(x + 1), 1, max));
  } catch (const lf::InputError&) {
    throw lf::InputError("--grid '" + text + "': expected ROWSxCOLS, integers 1.." +
                         std::to_string(max) + " (e.g. 72x96)");
  }
}

void apply_scene_size(const SceneOptions& o, lf::synth::PresetSize& size, double* pitch_y) {
  *pitch_y = 0;
  if (!o.mi.empty()) lf::parse_pitch(o.mi, size.mi, *pitch_y);
  if (!o.grid.empty()) parse_grid(o.grid, size.rows, size.cols);
}

void apply_scene_realism(const SceneOptions& o, lf::synth::Scene& s) {
  if (o.noise >= 0) s.noise = o.noise;
  if (o.vignetting >= 0) s.vignetting = o.vignetting;
}

}  // namespace lfapp
