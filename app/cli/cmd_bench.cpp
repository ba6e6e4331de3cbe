// `lfview bench`: run time against error for every algorithm (docs in
// README "Performance and accuracy").
#include <cstdio>
#include <memory>

#include "bench/bench.hpp"
#include "cli/commands.hpp"
#include "cli/number_options.hpp"
#include "lfview/render/camera.hpp"
#include "lfview/synth/scene_json.hpp"
#include "lfview/util/error.hpp"
#include "lfview/util/paths.hpp"

namespace lfapp {
namespace {

struct BenchCli {
  bool quick = false, stress = false, no_charts = false, quiet = false;
  std::vector<std::string> presets, scenes;
  std::string algos, mi, grid, out = "bench-out";
  int repeats = 0, design_seeds = -1;
  double noise = 0, vignetting = 0;  // applied to the presets
  std::vector<int> ref_crop;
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

bench::Options resolve(const BenchCli& c) {
  if (c.quick && c.stress) throw lf::InputError("--quick and --stress: choose one mode");
  bench::Options o;
  o.mode = c.stress ? bench::Mode::Stress : c.quick ? bench::Mode::Quick : bench::Mode::Full;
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
  if (!c.mi.empty()) lf::parse_pitch(c.mi, size.mi, py);
  char tail = 0;
  if (!c.grid.empty() &&
      (std::sscanf(c.grid.c_str(), "%dx%d%c", &size.rows, &size.cols, &tail) != 2 ||
       size.rows < 1 || size.cols < 1))
    throw lf::InputError("--grid '" + c.grid + "': expected ROWSxCOLS, integers >= 1");
  o.stress_size = size;
  std::vector<std::string> presets = c.presets;
  if (presets.empty() && c.scenes.empty() && o.mode != bench::Mode::Stress)
    presets = lf::synth::preset_names();
  for (const std::string& p : presets) {
    lf::synth::Scene s = lf::synth::make_preset(p, size);
    s.noise = c.noise, s.vignetting = c.vignetting;
    o.scenes.push_back({p, s});
  }
  for (const std::string& f : c.scenes) {
    std::string name = f.substr(f.find_last_of('/') + 1);
    o.scenes.push_back({name.substr(0, name.rfind('.')), lf::synth::load_scene(f)});
  }
  // The full run adds the thesis-size scene: the portrait at 72 x 96 MIs of 74 px.
  if (o.mode == bench::Mode::Full && c.presets.empty() && c.scenes.empty())
    o.scenes.push_back({"portrait-thesis", lf::synth::make_preset("portrait", {74, 72, 96})});
  return o;
}

}  // namespace

void register_bench(CLI::App& app) {
  auto c = std::make_shared<BenchCli>();
  CLI::App* cmd = app.add_subcommand("bench",
                                     "Benchmark every algorithm: time, memory and error against "
                                     "synthetic ground truth, with yardsticks.");
  cmd->add_flag("--quick", c->quick,
                "Quick run (under two minutes on 2 cores): the presets at 24x32 MIs of 74 px, a "
                "smaller parameter grid, 3 "
                "repeats. Default: the full run, which adds more parameters and the thesis-size "
                "portrait (72x96 MIs "
                "of 74 px).");
  cmd->add_flag(
      "--stress", c->stress,
      "Numerical stress run: sigma 1e-6..1e6, alpha 0..1e6, WSP 1..4, noise up to 20% of full "
      "scale, "
      "constant, saturated and 16-bit images. Reports every NaN/Inf (exit status 1 if any).");
  cmd->add_option("--preset", c->presets,
                  "Bench only these presets (repeatable). Default: all presets.");
  cmd->add_option("--scene", c->scenes,
                  "Also bench this scene file (.json, docs/scene-format.md); repeatable.");
  cmd->add_option(
      "--mi", c->mi,
      "Micro-image pitch of the presets in pixels. Default 74 (the thesis camera); --stress 37.");
  cmd->add_option("--grid", c->grid,
                  "Micro-image grid of the presets, ROWSxCOLS. Default 24x32; --stress 12x16.");
  cmd->add_option("--noise", c->noise,
                  "Sensor noise of the presets, standard deviation in 8-bit steps. Default 0.")
      ->check(CLI::Range(0.0, 255.0));
  cmd->add_option("--vignetting", c->vignetting,
                  "Vignetting strength 0..1 of the presets (as lfview synth). Default 0.")
      ->check(CLI::Range(0.0, 1.0));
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
  cmd->callback([c] {
    lf::require_output_folder("-o", c->out);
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
