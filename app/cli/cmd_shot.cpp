// `lfview shot`: the viewer's UI rendered headless through OSMesa into a PNG,
// deterministically (no ini file, fixed size, DPI and frame time, frames until
// the layout settles), and optionally compared with a reference picture: the
// screenshot tests' harness.
#include <cstdio>
#include <filesystem>
#include <memory>

#include "cli/commands.hpp"
#include "cli/image_output.hpp"
#include "cli/number_options.hpp"
#include "cli/size_option.hpp"
#include "cli/viewer_options.hpp"
#include "gl/gl_api.hpp"
#include "gl/headless_session.hpp"
#include "lfview/image/image_compare.hpp"
#include "lfview/image/image_io.hpp"
#include "lfview/util/error.hpp"
#include "lfview/util/paths.hpp"

namespace lfapp {
namespace {

struct ShotOptions {
  ViewerCliOptions viewer;
  std::string size = "960x600";
  std::string output, reference, diff;
  bool update = false;
  lf::CompareTolerance tolerance;
  long max_frames = 20000;
  int png_level = lf::kDefaultPngLevel;
};

// Runs the script and settles; returns the final picture.
lf::Image take_shot(const ShotOptions& o) {
  int w = 0, h = 0;
  parse_size(o.size, {64, 64}, w, h, "960x600");
  std::vector<ScriptCommand> script = viewer_script(o.viewer);
  const auto sources = viewer_sources(o.viewer);
  std::unique_ptr<lfgl::HeadlessSession> session;
  session = std::make_unique<lfgl::HeadlessSession>(w, h);  // lfgl::PlatformError: exit 3
  ViewerOptions vo;
  vo.deterministic = true;
  Viewer viewer(vo, nullptr);
  for (size_t i = 0; i < sources.size(); ++i) viewer.add_source(sources[i], i == 0);
  ScriptRunner runner(std::move(script), true);
  FILE* status = status_stream(o.output);
  runner.print = [status](const std::string& line) { std::fprintf(status, "%s\n", line.c_str()); };
  lfgl::HeadlessInput input;
  long frames = 0;
  auto ui = [&] { viewer.draw(); };
  while (!runner.done() && !runner.quit()) {
    input = runner.before_frame(viewer);
    session->frame(ui, input);
    lfgl::extra.Finish();  // the frame is complete: what the change-to-frame time ends on
    viewer.after_frame();
    if (++frames > o.max_frames)
      throw lf::InputError("shot: the script did not finish within the frame limit");
  }
  // Settle with the pointer where the script left it.
  input = runner.before_frame(viewer);
  lfgl::SettleOptions settle;
  lf::Image image = session->settle(
      ui, input,
      [&] {
        if (viewer.busy()) viewer.wait_for_worker(100);
        return !viewer.busy();
      },
      settle);
  // A file that did not load is an error, not a picture of the error screen.
  if (const std::string error = viewer.load_error(); !error.empty()) throw lf::InputError(error);
  return image;
}

}  // namespace

void register_shot(CLI::App& app) {
  auto o = std::make_shared<ShotOptions>();
  CLI::App* cmd = app.add_subcommand("shot",
                                     "Render the viewer's UI headless (OSMesa) into a PNG, "
                                     "deterministically; optionally compare it.");
  add_viewer_options(cmd, o->viewer, true);
  cmd->add_option("--size", o->size, "Window size WxH in pixels. Default 960x600.");
  cmd->add_option("-o,--output", o->output,
                  std::string("Output image of the shot (8-bit RGB); ") + kImageOutputHelp + ".")
      ->required();
  add_png_level_option(cmd, o->png_level);
  cmd->add_option(
      "--reference", o->reference,
      "Compare with this PNG: exit 1 if it differs beyond the tolerance or in size, 2 if it "
      "is missing or unreadable. The shot is written to -o either way.");
  cmd->add_option(
      "--diff", o->diff,
      "Where a failed comparison writes its difference image. Default: OUTPUT.diff.png.");
  cmd->add_flag(
      "--update", o->update,
      "Write the shot over the --reference file instead of comparing (after looking at it!).");
  number_in(cmd->add_option("--threshold", o->tolerance.threshold,
                            "8-bit steps a sample may differ without counting. Default 1."),
            {0, 65535});
  number_in(
      cmd->add_option("--max-share", o->tolerance.max_share_over,
                      "Share of pixels that may exceed the threshold. Default 0.0002 (0.02%)."),
      {0, 1});
  number_in(cmd->add_option("--ceiling", o->tolerance.ceiling,
                            "8-bit steps no sample may exceed. Default 3."),
            {0, 65535});
  cmd->callback([o] {
    lf::check_output_name(o->output);
    if (o->output != "-") lf::require_output_file("-o", o->output);
    if (!o->diff.empty()) lf::require_output_file("--diff", o->diff);
    const lf::Image shot = take_shot(*o);
    const lf::SaveOptions save{o->png_level};
    lf::save_image(o->output, shot, save);
    FILE* status = status_stream(o->output);
    std::fprintf(status, "%s: %dx%d shot\n", o->output.c_str(), shot.width(), shot.height());
    if (o->reference.empty()) return;
    if (o->update) {
      lf::save_image(o->reference, shot, save);
      std::fprintf(status, "%s: reference updated\n", o->reference.c_str());
      return;
    }
    lf::Image ref;
    try {
      ref = lf::load_image(o->reference);
    } catch (const lf::InputError& e) {
      std::fprintf(
          stderr,
          "lfview shot: reference %s is missing or unreadable (%s); the actual shot is %s\n",
          o->reference.c_str(), e.what(), o->output.c_str());
      throw ExitCode{kExitBadInput};
    }
    const lf::CompareResult r = lf::compare_images(shot, ref, o->tolerance);
    if (r.pass) {
      std::fprintf(status, "%s: matches %s (%s)\n", o->output.c_str(), o->reference.c_str(),
                   r.summary().c_str());
      return;
    }
    if (!r.same_shape) {
      std::fprintf(
          stderr,
          "lfview shot: %s is %dx%d with %d channels, reference %s is %dx%d with %d channels\n",
          o->output.c_str(), shot.width(), shot.height(), shot.channels(), o->reference.c_str(),
          ref.width(), ref.height(), ref.channels());
      throw ExitCode{kExitDiffers};
    }
    const std::string diff =
        o->diff.empty() ? std::filesystem::path(o->output).replace_extension(".diff.png").string()
                        : o->diff;
    lf::save_png(diff, lf::difference_image(shot, ref, o->tolerance.threshold));
    std::fprintf(stderr, "lfview shot: %s differs from %s: %s; actual %s, difference %s\n",
                 o->output.c_str(), o->reference.c_str(), r.summary().c_str(), o->output.c_str(),
                 diff.c_str());
    throw ExitCode{kExitDiffers};
  });
}

}  // namespace lfapp
