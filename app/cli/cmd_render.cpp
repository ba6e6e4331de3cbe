// `lfview render`: one rendering of a light field to a PNG.
#include <chrono>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <memory>

#include "cli/commands.hpp"
#include "cli/image_output.hpp"
#include "cli/light_field_options.hpp"
#include "cli/param_options.hpp"
#include "cli/progress.hpp"
#include "lfview/image/image_io.hpp"
#include "lfview/render/algorithms.hpp"
#include "lfview/render/disparity_io.hpp"
#include "lfview/util/error.hpp"
#include "lfview/util/format.hpp"
#include "lfview/util/paths.hpp"

namespace lfapp {
namespace {

// Wall and CPU (every thread's, the process's) milliseconds since the last
// lap: on a shared machine the CPU time is the steadier of the two.
class PhaseClock {
 public:
  struct Lap {
    double wall_ms = 0, cpu_ms = 0;
  };
  Lap lap() {
    const auto now = std::chrono::steady_clock::now();
    const double cpu = cpu_ms();
    const Lap l{std::chrono::duration<double, std::milli>(now - wall_).count(), cpu - cpu_};
    wall_ = now, cpu_ = cpu;
    return l;
  }

 private:
  static double cpu_ms() {
    timespec t{};
    clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
    return t.tv_sec * 1e3 + t.tv_nsec / 1e6;
  }
  std::chrono::steady_clock::time_point wall_ = std::chrono::steady_clock::now();
  double cpu_ = cpu_ms();
};

struct RenderOptions {
  LightFieldOptions lf;
  std::string algo = "sspb";
  ParamOptions params;
  int bits = 0;
  bool reference = false, quiet = false, timings = false;
  std::string kmap;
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
      ->type_name("NAME");
  add_param_options(cmd, o->params);
  cmd->add_option(
         "--kmap", o->kmap,
         "DM/DB: render from this patch-size map (CSV from `lfview depth`) instead of estimating; "
         "--block, --alpha and --max-disparity are then unused.")
      ->type_name("FILE");
  cmd->add_option("--bits", o->bits, "Output bit depth, 8 or 16. Default: the input's.")
      ->check(CLI::IsMember({8, 16}))
      ->type_name("8|16");
  cmd->add_flag("--reference", o->reference,
                "Use the slow double-precision reference implementation (for checking).");
  cmd->add_option("-o,--output", o->output, std::string("Output image; ") + kImageOutputHelp + ".")
      ->required()
      ->type_name("FILE");
  add_png_level_option(cmd, o->png_level);
  cmd->add_flag("-q,--quiet", o->quiet, "No progress lines on stderr.");
  cmd->add_flag("--timings", o->timings,
                "Also print where the time went: decode, estimate, render, quantise, encode "
                "(ms; `lfview bench` reads it).");
  cmd->callback([o] {
    lf::check_output_name(o->output);
    lf::RenderSettings s;
    s.algorithm = lf::parse_algorithm(o->algo);
    apply_param_options(o->params, s);  // bad or inapplicable values fail before decoding
    if (o->output != "-") lf::require_output_file("-o", o->output);
    if (!o->kmap.empty()) lf::require_input_file("--kmap", o->kmap);
    const bool all_in_focus = s.algorithm == lf::Algorithm::DM || s.algorithm == lf::Algorithm::DB;
    if (!o->kmap.empty() && !all_in_focus)
      throw lf::InputError("--kmap '" + o->kmap +
                           "': a patch-size map applies to --algo dm and db only");
    PhaseClock clock;
    const lf::LightField lf = open_light_field(o->lf);
    const PhaseClock::Lap decode = clock.lap();
    if (!o->kmap.empty()) {
      s.disparity = std::make_shared<const lf::DisparityMap>(lf::load_disparity_csv(o->kmap));
      if (s.disparity->rows != lf.grid.rows() || s.disparity->cols != lf.grid.cols())
        throw lf::InputError("--kmap '" + o->kmap + "': the map is " +
                             std::to_string(s.disparity->rows) + "x" +
                             std::to_string(s.disparity->cols) +
                             " (rows x cols) but the grid has " + std::to_string(lf.grid.rows()) +
                             "x" + std::to_string(lf.grid.cols()) + " micro images");
    }
    lf::RenderSettings with_camera = s;  // as lf::render sees them: the camera's flip
    with_camera.view.flip = lf.flip;
    lf::validate_settings(lf.grid, with_camera);  // bad input: one line, before any progress line
    const bool estimate = all_in_focus && !s.disparity;
    Progress progress("render", o->quiet);
    progress.stage("rendering " + o->algo + " from " + std::to_string(lf.grid.rows()) + "x" +
                   std::to_string(lf.grid.cols()) + " micro images" +
                   (estimate ? " (estimating the disparity first)" : ""));
    const int bits = o->bits ? o->bits : lf.image.bits();
    clock.lap();
    if (estimate && !o->reference) {
      // Estimated here with progress; the rendering finds the map in the cache.
      lf::EstimateHooks hooks;
      hooks.progress = progress.share();
      lf::disparity_for(lf, with_camera, lf::Implementation::Fast, hooks);
    }
    const PhaseClock::Lap estimating = clock.lap();  // the reference estimates inside render
    // The fast path renders straight into 8/16 bits (equal to quantising its floats).
    lf::Image out;
    PhaseClock::Lap render, quantise;
    if (o->reference) {
      const lf::ImageF f = lf::render(lf, s, lf::Implementation::Reference);
      render = clock.lap();
      out = lf::quantize(f, bits);
      quantise = clock.lap();
    } else {
      out = lf::render_image(lf, s, bits);
      render = clock.lap();
    }
    progress.stage("writing " + (o->output == "-" ? "the image to standard output" : o->output));
    lf::save_image(o->output, out, lf::SaveOptions{o->png_level});
    progress.done();
    const PhaseClock::Lap encode = clock.lap();
    FILE* status = lfapp::status_stream(o->output);
    std::fprintf(status, "%s: %s %dx%d, %d channels, %d-bit, rendered in %.1f ms\n",
                 o->output.c_str(), o->algo.c_str(), out.width(), out.height(), out.channels(),
                 bits, estimating.wall_ms + render.wall_ms + quantise.wall_ms);
    if (o->timings) {
      std::fprintf(status, "timings (wall ms / CPU ms):");
      const std::pair<const char*, PhaseClock::Lap> phases[] = {{"decode", decode},
                                                                {"estimate", estimating},
                                                                {"render", render},
                                                                {"quantise", quantise},
                                                                {"encode", encode}};
      for (const auto& [name, l] : phases)
        std::fprintf(status, " %s %.1f / %.1f%s", name, l.wall_ms, l.cpu_ms,
                     name == std::string("encode") ? "\n" : ",");
    }
  });
}

}  // namespace lfapp
