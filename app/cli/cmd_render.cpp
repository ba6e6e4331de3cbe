// `lfview render`: one rendering of a light field to a PNG.
#include <chrono>
#include <cstdio>
#include <memory>

#include "cli/commands.hpp"
#include "cli/light_field_options.hpp"
#include "lfview/algorithms.hpp"
#include "lfview/error.hpp"
#include "lfview/image_io.hpp"

namespace lfapp {
namespace {

struct RenderOptions {
  LightFieldOptions lf;
  std::string algo = "sspb";
  int patch = 0, window = 0;
  double sigma = lf::kDefaultSigma, sigma_x = 0, sigma_y = 0;
  int bits = 0;
  bool reference = false;
  std::string output;
};

}  // namespace

void register_render(CLI::App& app) {
  auto o = std::make_shared<RenderOptions>();
  CLI::App* cmd = app.add_subcommand("render", "Render a light field to a 2D image with one of the thesis's algorithms.");
  add_light_field_options(cmd, o->lf);
  cmd->add_option("--algo", o->algo, "Algorithm: av, ssp, sspb, dm or db. Default sspb.")->capture_default_str();
  CLI::Option* ps = cmd->add_option("--ps", o->patch,
                  "Patch size PS (SSP: 1..MI size; SSPB: odd). Default the largest odd size <= MI/5.");
  CLI::Option* ws = cmd->add_option("--ws", o->window,
                  "SSPB window size WS, odd, PS..MI size. Default PS x 1.5 rounded down to odd (eq. 31).");
  cmd->add_option("--sigma", o->sigma, "Gaussian sigma of the blending window, both axes. Default 8.");
  CLI::Option* sx = cmd->add_option("--sigma-x", o->sigma_x, "Horizontal sigma (overrides --sigma).");
  CLI::Option* sy = cmd->add_option("--sigma-y", o->sigma_y, "Vertical sigma (overrides --sigma).");
  cmd->add_option("--bits", o->bits, "Output bit depth, 8 or 16. Default: the input's.")->check(CLI::IsMember({8, 16}));
  cmd->add_flag("--reference", o->reference,
                "Use the slow double-precision reference implementation (for checking).");
  cmd->add_option("-o,--output", o->output, "Output PNG file.")->required();
  cmd->callback([o, ps, ws, sx, sy] {
    lf::RenderSettings s;
    s.algorithm = lf::parse_algorithm(o->algo);
    const lf::LightField lf = open_light_field(o->lf);
    s.view = view_params(o->lf);
    s.patch = o->patch;
    s.window = o->window;
    s.sigma_x = sx->count() ? o->sigma_x : o->sigma;
    s.sigma_y = sy->count() ? o->sigma_y : o->sigma;
    // 0 means "default" inside RenderSettings; a 0 the user typed is an error.
    if (ps->count() && o->patch < 1)
      throw lf::InputError("--ps " + std::to_string(o->patch) + ": the patch size must be >= 1, at most the MI size");
    if (ws->count() && o->window < 1)
      throw lf::InputError("--ws " + std::to_string(o->window) + ": the window size must be >= 1, at most the MI size");
    const auto t0 = std::chrono::steady_clock::now();
    const lf::ImageF out =
        lf::render(lf, s, o->reference ? lf::Implementation::Reference : lf::Implementation::Fast);
    const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
    const int bits = o->bits ? o->bits : lf.image.bits();
    lf::save_png(o->output, lf::quantize(out, bits));
    std::printf("%s: %s %dx%d, %d channels, %d-bit, rendered in %.1f ms\n", o->output.c_str(), o->algo.c_str(),
                out.width, out.height, out.channels, bits, ms);
  });
}

}  // namespace lfapp
