// `lfview depth`: estimate the patch-size (disparity) map of a light field
// and write it as CSV, a colour-mapped picture or raw 16-bit gray.
#include <chrono>
#include <cstdio>
#include <memory>

#include "cli/commands.hpp"
#include "cli/image_output.hpp"
#include "cli/light_field_options.hpp"
#include "cli/param_options.hpp"
#include "cli/progress.hpp"
#include "lfview/image/image_io.hpp"
#include "lfview/render/algorithms.hpp"
#include "lfview/render/disparity_cache.hpp"
#include "lfview/render/disparity_io.hpp"
#include "lfview/render/reference.hpp"
#include "lfview/util/error.hpp"
#include "lfview/util/format.hpp"
#include "lfview/util/paths.hpp"

namespace lfapp {
namespace {

struct DepthOptions {
  LightFieldOptions lf;
  ParamOptions params;  // the estimator's rows of the parameter table
  bool raw = false, reference = false, quiet = false;
  std::string output;
  int png_level = lf::kDefaultPngLevel;
};

bool ends_with(const std::string& s, const std::string& tail) {
  return s.size() >= tail.size() && s.compare(s.size() - tail.size(), tail.size(), tail) == 0;
}

}  // namespace

void register_depth(CLI::App& app) {
  auto o = std::make_shared<DepthOptions>();
  CLI::App* cmd = app.add_subcommand("depth",
                                     "Estimate the patch-size (disparity) map K, one integer per "
                                     "micro image, and print its statistics.");
  add_light_field_options(cmd, o->lf);
  add_param_options(cmd, o->params, [](const lf::ParamDef& d) { return d.estimator; });
  cmd->add_flag(
      "--raw", o->raw,
      "With a .png output: write K itself as 16-bit gray, one pixel per MI. Default off.");
  cmd->add_flag("-q,--quiet", o->quiet, "No progress lines on stderr.");
  cmd->add_flag("--reference", o->reference,
                "Use the slow reference estimator (for checking; the map is identical).");
  cmd->add_option("-o,--output", o->output,
                  "Output: K.csv (one line per MI row, comma-separated integers) or a picture "
                  "(colour map with a legend of patch sizes; see --raw) where " +
                      std::string(kImageOutputHelp) + ".")
      ->required();
  add_png_level_option(cmd, o->png_level);
  cmd->callback([o] {
    const bool csv = ends_with(o->output, ".csv"), png = !csv;
    if (png) {
      try {
        lf::check_output_name(o->output);
      } catch (const lf::InputError&) {
        throw lf::InputError(
            "-o '" + o->output +
            "': the output must be .csv (the map) or a picture: " + kImageOutputHelp);
      }
    }
    if (o->raw && !png) throw lf::InputError("--raw: applies to a picture output only");
    lf::RenderSettings settings;
    settings.algorithm = lf::Algorithm::DM;  // the estimator's parameters are DM's
    apply_param_options(o->params, settings);
    if (o->output != "-") lf::require_output_file("-o", o->output);
    const lf::LightField lf = open_light_field(o->lf);
    const lf::DisparityParams p = lf::resolve(lf.grid, lf::disparity_params(settings));
    const auto t0 = std::chrono::steady_clock::now();
    Progress progress("depth", o->quiet);
    progress.stage("estimating " + std::to_string(lf.grid.rows()) + "x" +
                   std::to_string(lf.grid.cols()) + " micro images");
    lf::EstimateHooks hooks;
    hooks.progress = progress.share();
    const lf::DisparityMap k = o->reference ? lf::reference::estimate_disparity(lf, p)
                                            : lf::estimate_disparity(lf, p, hooks);
    progress.done();
    const double ms =
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
    if (csv)
      lf::save_disparity_csv(o->output, k);
    else
      lf::save_image(o->output, o->raw ? lf::disparity_raw_image(k) : lf::disparity_picture(k),
                     lf::SaveOptions{o->png_level});
    const lf::DisparityStats s = lf::disparity_stats(k);
    const std::string how = p.method == lf::DisparityMethod::Thesis
                                ? "alpha " + lf::fmt_num(p.alpha)
                                : "robust, searched " + std::to_string(k.search_lo) + ".." +
                                      std::to_string(k.search_hi) + ", " +
                                      std::to_string(k.textureless) + " textureless";
    FILE* status = status_stream(o->output);
    std::fprintf(status,
                 "%s: %dx%d patch-size map (block %d, %s, PoV %d,%d), estimated in %.1f ms\n",
                 o->output.c_str(), k.rows, k.cols, p.block, how.c_str(), p.view.pov_row,
                 p.view.pov_col, ms);
    std::fprintf(status, "min %d  max %d  mean %.4f  median %g  mode %d  std %.4f\n", s.min, s.max,
                 s.mean, s.median, s.mode, s.std);
  });
}

}  // namespace lfapp
