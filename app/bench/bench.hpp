#pragma once
// `lfview bench`: every algorithm over a grid of parameters and scenes, timed
// against two yardsticks (the reference implementation and the memory floor)
// and scored against the synthetic ground truth.
#include <string>
#include <vector>

#include "bench/designs.hpp"
#include "bench/speed.hpp"
#include "lfview/render/algorithms.hpp"
#include "lfview/synth/synth.hpp"

namespace lfapp::bench {

enum class Mode { Full, Quick, Stress, Speed };  // Speed: the speed group alone

struct SceneEntry {
  std::string name;
  lf::synth::Scene scene;
};

struct Options {
  Mode mode = Mode::Full;
  std::vector<SceneEntry> scenes;
  lf::synth::PresetSize stress_size{37, 12, 16};  // the base scene of --stress
  std::vector<lf::Algorithm> algorithms;          // empty: all
  int repeats = 5;
  int ref_rows = 4, ref_cols = 6;  // reference crop, in micro images
  std::string out_dir = "bench-out";
  bool chart = true;
  bool progress = true;  // one line per run on stderr
  // The design rows (bench/designs.hpp): seeds per number of trials (0: none).
  int design_seeds = 16;
  std::vector<int> design_trials = {56, 112, 224};
  // The speed group (bench/speed.hpp): in the full and quick runs unless
  // --preset, --scene or --no-speed; alone with --speed.
  bool speed = false;
  SpeedOptions speed_options;
};

// Where DM and DB take their patch-size map from.
enum class MapSource { None, Estimate, Truth };

// One algorithm with one parameter set.
struct Case {
  lf::RenderSettings settings;
  std::string params;  // "ps=9 ws=13 sigma=8"; no commas (CSV)
  // DM/DB: the estimator's map at settings.alpha (timed on its own, in the
  // estimator rows), or the ground-truth map (rendering error alone).
  MapSource map = MapSource::None;
};

// The estimator's parameter grid for a mode: the thesis's method at each
// alpha, and the robust method (docs/robust-estimator.md).
struct EstimatorSetting {
  lf::DisparityMethod method = lf::DisparityMethod::Thesis;
  double alpha = 0;
  // Robust only: its skips switched off, to show what they save and that
  // the map stays (docs/robust-estimator.md sections 5-6).
  lf::DisparitySearch search = lf::DisparitySearch::Auto;
  bool skip_textureless = true;
  // "alpha=0.0625", "robust", "robust search=full" or "robust skip=off": the rows' params
  std::string label() const;
  bool is_default_robust() const;  // the robust method as defined (both skips on)
};
std::vector<EstimatorSetting> estimator_settings(Mode mode);
// The setting whose map a DM/DB case renders from.
EstimatorSetting estimator_setting(const lf::RenderSettings& s);

// The parameter grid for a scene: patch sizes at the presets' fractions of
// the MI (0.19, 0.24, 0.30), windows, sigmas, alphas and WSPs; --quick
// takes a subset.
std::vector<Case> plan(const lf::synth::Scene& scene, Mode mode,
                       const std::vector<lf::Algorithm>& algorithms);

// One rendering run: time, memory, accuracy and the two yardsticks.
struct Run {
  std::string scene, group, algorithm, params;
  int out_width = 0, out_height = 0, scale = 0, repeats = 0;
  double time_median_ms = 0, time_min_ms = 0, time_max_ms = 0, spread_pct = 0;
  double peak_mb = 0;
  double psnr = 0, ssim = 0;                // at the rendering's own scale
  int common_scale = 0;                     // the scene's largest patch size M
  double psnr_common = 0, ssim_common = 0;  // resized (bilinear) to M pixels per MI
  double ref_crop_ms = 0, ref_scaled_ms = 0, vs_reference = 0, ref_max_diff = 0;
  double floor_read_mb = 0, floor_write_mb = 0, floor_ms = 0, vs_floor = 0;
};

// One run of the disparity (patch-size) estimator.
struct EstimateRun {
  std::string scene, group, params;
  int repeats = 0;
  double time_median_ms = 0, time_min_ms = 0, time_max_ms = 0, spread_pct = 0;
  // Median CPU time of the process (every thread) per call: steadier than
  // the wall time on a loaded machine.
  double cpu_ms = 0;
  double peak_mb = 0;
  double exact_textured = 0, mae_textured = 0, exact_all = 0, mae_all = 0;
  int textured = 0, total = 0;
  // Share of the textured MIs whose sub-pixel K (the integer K for the
  // thesis's method) lies within 0.25 of the unrounded true K.
  double subpixel_within = 0;
  // Robust: the disparities searched (lo..hi of 0..D) and the MIs without
  // texture; for its variants, against the default robust map: MIs whose K
  // differs, the largest change of the sub-pixel K and of the confidence.
  int search_lo = 0, search_hi = 0, textureless = 0;
  int k_differs = -1;
  double subpixel_change = 0, confidence_change = 0;
  // Reference on the crop, scaled per micro image; share of the crop's MIs
  // where the fast map equals the reference map (1 = identical).
  double ref_crop_ms = 0, ref_scaled_ms = 0, vs_reference = 0, ref_agree = 0;
  double floor_read_mb = 0, floor_write_mb = 0, floor_ms = 0, vs_floor = 0;
};

// --region (docs/subpixel-rendering.md section 2): a DM/DB case rendered for
// the central quarter of the grid only, against the whole rendering.
struct RegionRun {
  std::string scene, algorithm, params, region;  // region "R,C,H,W"
  double whole_ms = 0, region_ms = 0;
  bool byte_equal = false;  // the region's pixels are the whole rendering's
};

struct Report {
  Mode mode = Mode::Full;
  std::string machine, memory_method;
  int repeats = 0;
  std::vector<Run> runs;
  std::vector<EstimateRun> estimates;
  std::vector<RegionRun> regions;
  DesignRows designs;
  bool has_speed = false;
  SpeedReport speed;
  std::vector<std::string> notes;  // skipped algorithms and cases
  double total_seconds = 0;
};

Report run_bench(const Options& options);

// The first rows x cols micro images of a light field, as a light field.
lf::LightField crop_light_field(const lf::LightField& lf, int rows, int cols);
// "37px 24x32": scenes with one name are timed and scored together.
std::string group_name(const lf::synth::Scene& scene);

// bench.csv, bench.md and one chart per group of same-size scenes
// (bench-GROUP.png) in the output folder; returns the Markdown.
std::string write_report(const Report& report, const Options& options);

// Summary over the scenes of one group: one row per algorithm + parameters.
struct SummaryRow {
  std::string group, algorithm, params;
  int scenes = 0;
  double time_ms = 0, vs_reference = 0, vs_floor = 0, psnr = 0, ssim = 0, peak_mb = 0,
         spread_pct = 0;
  double psnr_common = 0, ssim_common = 0;
  // No other row of the group is both faster and more accurate (PSNR at the
  // common scale, where outputs of every size are compared alike).
  bool pareto = false;
};
std::vector<SummaryRow> summarize_runs(const std::vector<Run>& runs);

// `--stress`: the numerically risky inputs; returns the number of NaN/Inf found.
int run_stress(const Options& options, std::string& markdown);

}  // namespace lfapp::bench
