// `lfview render`: one rendering of a light field to a PNG.
#include <chrono>
#include <cmath>
#include <cstdio>
#include <memory>

#include "cli/commands.hpp"
#include "cli/image_output.hpp"
#include "cli/light_field_options.hpp"
#include "cli/number_options.hpp"
#include "cli/progress.hpp"
#include "lfview/image/image_io.hpp"
#include "lfview/render/algorithms.hpp"
#include "lfview/render/disparity_io.hpp"
#include "lfview/util/error.hpp"
#include "lfview/util/format.hpp"
#include "lfview/util/paths.hpp"

namespace lfapp {
namespace {

struct RenderOptions {
  LightFieldOptions lf;
  std::string algo = "sspb";
  int patch = 0, window = 0;
  double sigma = lf::kDefaultSigma, sigma_x = 0, sigma_y = 0;
  int bits = 0;
  bool reference = false, quiet = false;
  // DM / DB
  int block = 0, max_disparity = -1;
  double alpha = lf::kDefaultAlpha, wsp = lf::kDefaultWsp;
  std::string kmap, method = "thesis";
  std::string output;
  int png_level = lf::kDefaultPngLevel;
};

}  // namespace

void register_render(CLI::App& app) {
  auto o = std::make_shared<RenderOptions>();
  CLI::App* cmd = app.add_subcommand(
      "render", "Render a light field to a 2D image with one of the thesis's algorithms.");
  add_light_field_options(cmd, o->lf);
  cmd->add_option("--algo", o->algo, "Algorithm: av, ssp, sspb, dm or db. Default sspb.")
      ->capture_default_str();
  integer_in(
      cmd->add_option(
          "--ps", o->patch,
          "Patch size PS (SSP: 1..MI size; SSPB: odd). Default the largest odd size <= MI/5."),
      1, kMaxPixelSize);
  integer_in(
      cmd->add_option(
          "--ws", o->window,
          "SSPB window size WS, odd, PS..MI size. Default PS x 1.5 rounded down to odd (eq. 31)."),
      1, kMaxPixelSize);
  number_in(cmd->add_option("--sigma", o->sigma,
                            "Gaussian sigma of the blending window, both axes. Default 8."),
            kPositive);
  CLI::Option* sx = number_in(
      cmd->add_option("--sigma-x", o->sigma_x, "Horizontal sigma (overrides --sigma)."), kPositive);
  CLI::Option* sy = number_in(
      cmd->add_option("--sigma-y", o->sigma_y, "Vertical sigma (overrides --sigma)."), kPositive);
  integer_in(cmd->add_option("--block", o->block,
                             "DM/DB: odd block size B of the disparity estimation, 1..MI size. "
                             "Default the largest odd "
                             "size <= 3/8 of the MI (27 for 74-pixel MIs)."),
             1, kMaxPixelSize);
  number_in(cmd->add_option("--alpha", o->alpha,
                            "DM/DB: regularisation alpha >= 0 of the estimation (eq. 16); 0 is the "
                            "plain model. Default 0.0625."),
            {0, HUGE_VAL});
  cmd->add_option("--method", o->method,
                  "DM/DB: disparity estimator, thesis (spec section 5, the default) or robust "
                  "(docs/robust-estimator.md; ignores --alpha).");
  number_in(cmd->add_option("--wsp", o->wsp,
                            "DB: window size percentage, a factor 1..64: each window is its patch "
                            "size times WSP, rounded "
                            "down to odd. Default 2."),
            {1, 64});
  cmd->add_option(
      "--kmap", o->kmap,
      "DM/DB: render from this patch-size map (CSV from `lfview depth`) instead of estimating; "
      "--block, --alpha and --max-disparity are then unused.");
  integer_in(cmd->add_option("--max-disparity", o->max_disparity,
                             "DM/DB: search disparities 0..N only. Faster, but CHANGES the map "
                             "wherever the scene has larger "
                             "disparities. Default: every candidate (the spec)."),
             0, kMaxPixelSize);
  cmd->add_option("--bits", o->bits, "Output bit depth, 8 or 16. Default: the input's.")
      ->check(CLI::IsMember({8, 16}));
  cmd->add_flag("--reference", o->reference,
                "Use the slow double-precision reference implementation (for checking).");
  cmd->add_option("-o,--output", o->output, std::string("Output image; ") + kImageOutputHelp + ".")
      ->required();
  add_png_level_option(cmd, o->png_level);
  cmd->add_flag("-q,--quiet", o->quiet, "No progress lines on stderr.");
  cmd->callback([o, cmd, sx, sy] {
    lf::check_output_name(o->output);
    lf::RenderSettings s;
    s.algorithm = lf::parse_algorithm(o->algo);
    if (o->output != "-") lf::require_output_file("-o", o->output);
    if (!o->kmap.empty()) lf::require_input_file("--kmap", o->kmap);
    const lf::LightField lf = open_light_field(o->lf);
    s.view = view_params(o->lf);
    s.patch = o->patch;
    s.window = o->window;
    s.sigma_x = sx->count() ? o->sigma_x : o->sigma;
    s.sigma_y = sy->count() ? o->sigma_y : o->sigma;
    s.block = o->block;
    s.alpha = o->alpha;
    s.wsp = o->wsp;
    s.max_disparity = o->max_disparity;
    s.method = lf::parse_disparity_method(o->method);
    if (cmd->count("--block") && (o->block < 1 || o->block % 2 == 0))
      throw lf::InputError("--block " + std::to_string(o->block) +
                           ": the block size must be odd and >= 1");
    const bool all_in_focus = s.algorithm == lf::Algorithm::DM || s.algorithm == lf::Algorithm::DB;
    if (!o->kmap.empty() && !all_in_focus)
      throw lf::InputError("--kmap '" + o->kmap +
                           "': a patch-size map applies to --algo dm and db only");
    if (!o->kmap.empty()) {
      s.disparity = std::make_shared<const lf::DisparityMap>(lf::load_disparity_csv(o->kmap));
      if (s.disparity->rows != lf.grid.rows() || s.disparity->cols != lf.grid.cols())
        throw lf::InputError("--kmap '" + o->kmap + "': the map is " +
                             std::to_string(s.disparity->rows) + "x" +
                             std::to_string(s.disparity->cols) +
                             " (rows x cols) but the grid has " + std::to_string(lf.grid.rows()) +
                             "x" + std::to_string(lf.grid.cols()) + " micro images");
    }
    lf::validate_settings(lf.grid, s);  // bad input is one line, before any progress line
    Progress progress("render", o->quiet);
    progress.stage("rendering " + o->algo + " from " + std::to_string(lf.grid.rows()) + "x" +
                   std::to_string(lf.grid.cols()) + " micro images" +
                   (all_in_focus && !s.disparity ? " (estimating the disparity first)" : ""));
    lf::EstimateHooks hooks;
    hooks.progress = progress.share();
    const auto t0 = std::chrono::steady_clock::now();
    const lf::ImageF out = lf::render(
        lf, s, o->reference ? lf::Implementation::Reference : lf::Implementation::Fast, hooks);
    const double ms =
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
    const int bits = o->bits ? o->bits : lf.image.bits();
    progress.stage("writing " + (o->output == "-" ? "the image to standard output" : o->output));
    lf::save_image(o->output, lf::quantize(out, bits), lf::SaveOptions{o->png_level});
    progress.done();
    std::fprintf(lfapp::status_stream(o->output),
                 "%s: %s %dx%d, %d channels, %d-bit, rendered in %.1f ms\n", o->output.c_str(),
                 o->algo.c_str(), out.width, out.height, out.channels, bits, ms);
  });
}

}  // namespace lfapp
