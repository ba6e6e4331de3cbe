// `lfview bench`: run time against error for every algorithm (docs in
// README "Performance and accuracy").
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <memory>

#include "bench/bench.hpp"
#include "bench/process.hpp"
#include "bench/real_cameras.hpp"
#include "cli/commands.hpp"
#include "cli/number_options.hpp"
#include "cli/scene_options.hpp"
#include "lfview/image/image_io.hpp"
#include "lfview/synth/scene_json.hpp"
#include "lfview/util/error.hpp"
#include "lfview/util/paths.hpp"

namespace lfapp {
namespace {

struct BenchCli {
  bool quick = false, stress = false, speed = false, no_speed = false, no_charts = false,
       quiet = false;
  std::vector<std::string> presets, scenes;
  std::string algos, out = "bench-out", baseline;
  int repeats = 0, design_seeds = -1;
  SceneOptions presets_size_and_realism;  // --mi, --grid, --noise, --vignetting
  std::vector<int> ref_crop;
  // The speed group's process helper (bench/process.hpp), not for users.
  std::string measure_child;
  std::vector<std::string> child;
};

std::vector<lf::Algorithm> parse_algorithms(const std::string& list) {
  std::vector<lf::Algorithm> out;
  size_t start = 0;
  while (start <= list.size() && !list.empty()) {
    const size_t comma = list.find(',', start);
    out.push_back(lf::parse_algorithm(list.substr(start, comma - start)));
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
  return out;
}

// The speed group: alone (--speed, at --mi/--grid, default thesis size), or
// at thesis size in the full and quick runs of every preset; the process
// rows at about half the in-process repetitions.
void resolve_speed(const BenchCli& c, bench::Options& o) {
  const bool alone = o.mode == bench::Mode::Speed;
  o.speed = alone ||
            (o.mode != bench::Mode::Stress && c.presets.empty() && c.scenes.empty() && !c.no_speed);
  if (!c.baseline.empty() && !o.speed)
    throw lf::InputError(
        "--baseline: applies to the speed group (--speed, or a full or quick "
        "run without --preset, --scene or --no-speed)");
  if (!o.speed) return;
  bench::SpeedOptions& s = o.speed_options;
  if (alone) {
    o.design_seeds = 0;
    double py = 0;
    apply_scene_size(c.presets_size_and_realism, s.size, &py);
  }
  s.repeats = o.repeats;
  s.process_repeats = std::max(1, (o.repeats + 1) / 2);
  s.work_dir = o.out_dir + "/speed";
  s.progress = o.progress;
  if (!c.baseline.empty()) {
    if (access(c.baseline.c_str(), X_OK) != 0 || !std::filesystem::is_regular_file(c.baseline))
      throw lf::InputError("--baseline '" + c.baseline + "': not an executable file");
    s.baseline = std::filesystem::absolute(c.baseline).string();
  }
}

bench::Options resolve(const BenchCli& c) {
  if (c.quick + c.stress + c.speed > 1)
    throw lf::InputError("--quick, --stress and --speed: choose one mode");
  bench::Options o;
  o.mode = c.stress  ? bench::Mode::Stress
           : c.speed ? bench::Mode::Speed
           : c.quick ? bench::Mode::Quick
                     : bench::Mode::Full;
  o.repeats = c.repeats > 0 ? c.repeats : c.quick ? 3 : 5;
  o.algorithms = parse_algorithms(c.algos);
  o.out_dir = c.out;
  o.chart = !c.no_charts;
  o.progress = !c.quiet;
  // --quick: fewer seeds and budgets (the design rows take about 2 s instead of 7).
  if (o.mode == bench::Mode::Quick) o.design_seeds = 8, o.design_trials = {56, 112};
  if (c.design_seeds >= 0) o.design_seeds = c.design_seeds;
  if (c.ref_crop.size() == 2) {
    if (c.ref_crop[0] < 1 || c.ref_crop[1] < 1)
      throw lf::InputError("--ref-crop: rows and columns of the reference crop must be >= 1");
    o.ref_rows = c.ref_crop[0], o.ref_cols = c.ref_crop[1];
  }
  // Presets run at 74-pixel MIs (the thesis camera) on a 24x32 grid; the
  // stress scene is smaller (37 px, 12x16): it renders many more cases.
  const bool stress = o.mode == bench::Mode::Stress;
  lf::synth::PresetSize size{stress ? 37.0 : 74.0, stress ? 12 : 24, stress ? 16 : 32};
  double py = 0;
  apply_scene_size(c.presets_size_and_realism, size, &py);
  o.stress_size = size;
  std::vector<std::string> presets = c.presets;
  if (presets.empty() && c.scenes.empty() && o.mode != bench::Mode::Stress &&
      o.mode != bench::Mode::Speed)
    presets = lf::synth::preset_names();
  for (const std::string& p : presets) {
    lf::synth::Scene s = lf::synth::make_preset(p, size);
    if (py > 0) s.grid.pitch_y = py;
    apply_scene_realism(c.presets_size_and_realism, s);
    o.scenes.push_back({p, s});
  }
  for (const std::string& f : c.scenes) {
    std::string name = f.substr(f.find_last_of('/') + 1);
    o.scenes.push_back({name.substr(0, name.rfind('.')), lf::synth::load_scene(f)});
  }
  // The full run adds the thesis-size scene: the portrait at 72 x 96 MIs of 74 px.
  if (o.mode == bench::Mode::Full && c.presets.empty() && c.scenes.empty())
    o.scenes.push_back({"portrait-thesis", lf::synth::make_preset("portrait", {74, 72, 96})});
  resolve_speed(c, o);
  return o;
}

}  // namespace

void register_bench(CLI::App& app) {
  auto c = std::make_shared<BenchCli>();
  CLI::App* cmd = app.add_subcommand("bench",
                                     "Benchmark every algorithm: time, memory and error against "
                                     "synthetic ground truth, with yardsticks.");
  cmd->add_flag("--quick", c->quick,
                "Quick run: the presets at 24x32 MIs of 74 px, a smaller parameter grid, 3 "
                "repeats, and the speed group at thesis size (see --speed) at 3 repetitions and "
                "2 runs per process. Default: the full run, which adds more parameters and the "
                "thesis-size portrait (72x96 MIs of 74 px).");
  cmd->add_flag(
      "--stress", c->stress,
      "Numerical stress run: sigma 1e-6..1e6, alpha 0..1e6, WSP 1..4, noise up to 20% of full "
      "scale, "
      "constant, saturated and 16-bit images. Reports every NaN/Inf (exit status 1 if any).");
  cmd->add_flag("--speed", c->speed,
                "Only the speed group: at thesis size (or --mi, --grid) each kernel against its "
                "copy floor, the estimator, whole `render` and `info` processes, the viewer's "
                "change-to-frame latency, peak memory per input format, 1 against 2 threads. "
                "The full and quick runs include it at thesis size unless --preset, --scene or "
                "--no-speed.");
  cmd->add_flag("--no-speed", c->no_speed, "Leave the speed group out of a full or quick run.");
  cmd->add_option("--baseline", c->baseline,
                  "Another lfview binary (an older build) whose processes the speed group runs "
                  "beside this one's, alternately, for before/after figures.")
      ->type_name("FILE");
  cmd->add_option("--preset", c->presets,
                  "Bench only these presets (repeatable). Default: all presets.");
  cmd->add_option("--scene", c->scenes,
                  "Also bench this scene file (.json, docs/scene-format.md); repeatable.");
  add_scene_options(cmd, c->presets_size_and_realism,
                    {"of the presets", "74 (the thesis camera; --stress 37, square)",
                     "24x32 (--stress 12x16)", "0"});
  cmd->add_option("--algo", c->algos,
                  "Comma-separated algorithms to bench (av,ssp,sspb,dm,db). Default: all.");
  integer_in(cmd->add_option("--repeats", c->repeats,
                             "Timed runs per case (the median is reported). Default 5, --quick 3."),
             1, 1000);
  integer_in(cmd->add_option("--design-seeds", c->design_seeds,
                             "Seeds of the design rows (adaptive against random and full "
                             "designs on simulated voters); 0 leaves them out. Default 16, "
                             "--quick 8."),
             0, 1000);
  cmd->add_option("--ref-crop", c->ref_crop,
                  "Rows,cols of micro images the reference implementation runs on. Default 4,6.")
      ->delimiter(',')
      ->expected(2);
  cmd->add_option("-o,--output,--out", c->out,
                  "Folder for bench.csv, bench.md, bench-estimator.csv, bench-designs.csv and the "
                  "charts (stress.csv, stress.md). Default "
                  "bench-out.")
      ->capture_default_str();
  // The same names as analyze and batch: --no-charts, -q/--quiet (--no-chart still works).
  cmd->add_flag("--no-charts", c->no_charts,
                "Do not draw the charts (no gnuplot needed). Default: draw them.");
  cmd->add_flag("--no-chart", c->no_charts)->group("");
  cmd->add_flag("-q,--quiet", c->quiet, "No progress lines on stderr. Default: one line per run.");
  cmd->add_option("--measure-child", c->measure_child)->group("");
  cmd->add_option("child", c->child)->group("");
  auto real = std::make_shared<int>(0);
  integer_in(cmd->add_option("--real-cameras", *real,
                             "Instead: the real-camera accuracy rows (issue 13): calibrate on N "
                             "random synthetic cameras, the real image, and one scene on "
                             "rectangular, hexagonal and rotated grids, small and at thesis "
                             "size (times); writes "
                             "OUT/real-cameras.md. N >= 3; 51 in the README."),
             3, 100000)
      ->type_name("N");
  auto real_image = std::make_shared<std::string>();
  cmd->add_option("--real-image", *real_image,
                  "With --real-cameras: the real lenslet image to calibrate too "
                  "(../shared/data/real/plenopticjs-253a-crop.jpg).")
      ->type_name("FILE");
  cmd->callback([c, real, real_image] {
    if (!c->measure_child.empty()) std::exit(bench::measure_child(c->measure_child, c->child));
    if (!c->child.empty())
      throw lf::InputError("unexpected argument '" + c->child[0] + "' (see --help)");
    lf::require_output_folder("-o", c->out);
    if (*real > 0) {
      if (!real_image->empty()) lf::require_input_file("--real-image", *real_image);
      const std::string md = bench::run_real_cameras(*real, 13, *real_image, !c->quiet) +
                             bench::run_grid_speed_at_thesis_size(7, !c->quiet);
      std::filesystem::create_directories(c->out);
      lf::save_text_atomically(c->out + "/real-cameras.md", md);
      std::fputs(md.c_str(), stdout);
      return;
    }
    const bench::Options o = resolve(*c);
    if (o.mode == bench::Mode::Stress) {
      std::string md;
      const int bad = bench::run_stress(o, md);
      std::fputs(md.c_str(), stdout);
      if (bad > 0) {
        std::fprintf(stderr, "lfview bench: --stress found %d NaN/Inf values\n", bad);
        std::exit(1);
      }
      return;
    }
    const bench::Report rep = bench::run_bench(o);
    std::fputs(bench::write_report(rep, o).c_str(), stdout);
    if (o.progress)
      std::fprintf(stderr, "lfview bench: wrote %s/bench.csv, bench.md%s in %.1f s\n",
                   o.out_dir.c_str(), o.chart ? " and charts" : "", rep.total_seconds);
  });
}

}  // namespace lfapp
