#pragma once
// The bench's speed group: where the user waits, at thesis size (the
// portrait preset, 72x96 micro images of 74 px). Each kernel against a
// robust copy floor (fresh output included), the estimator, whole CLI
// processes (`render --algo db` phase by phase, `info`), the viewer's
// change-to-frame latency, peak memory per input format and the speed-up of
// two threads over one; the process rows optionally side by side with
// another lfview binary (--baseline), the two interleaved run by run.
#include <string>
#include <vector>

#include "bench/probe.hpp"
#include "lfview/render/algorithms.hpp"
#include "lfview/synth/synth.hpp"

namespace lfapp::bench {

struct SpeedOptions {
  lf::synth::PresetSize size{74, 72, 96};
  int repeats = 5;          // in-process repetitions (and viewer changes)
  int process_repeats = 3;  // runs of each process per binary
  std::string baseline;     // another lfview binary, or empty
  std::string work_dir;     // the inputs and outputs of the process rows
  bool progress = true;
};

// Medians, extremes and spread of one quantity; n == 0: not measured.
struct Measure {
  Timing t;
  int n = 0;
};
Measure measure(const std::vector<double>& values);

// One kernel in process, a fresh output per call: lf::render's float image
// (as the figures) against the copy floor of its bytes, with 1 and 2
// threads; straight into 8-bit (the CLI's storage) against that floor; and
// the time each binary's `lfview render` reports ("rendered in").
struct KernelRow {
  std::string algorithm, params;
  lf::RenderSettings settings;                     // DM/DB: from the true map
  double read_mb = 0, write_mb = 0, floor_ms = 0;  // float output
  double write_u8_mb = 0, floor_u8_ms = 0;         // 8-bit output
  Measure time, time_1_thread, time_u8;
  Measure cli_self, cli_base;
  double vs_floor() const { return time.t.median / floor_ms; }
  double u8_vs_floor() const { return time_u8.t.median / floor_u8_ms; }
  double speedup() const { return time_1_thread.t.median / time.t.median; }
};

// The estimator at its defaults: in process (1 and 2 threads), and as each
// binary's `lfview depth` reports it; whether the two maps are identical.
struct EstimateRow {
  Measure time, time_1_thread, cli_self, cli_base;
  bool compared = false, identical = false;
};

// A whole process of each binary: wall and CPU time, peak memory.
struct ProcessRow {
  std::string name;  // "render --algo db", "info --mi 74"
  Measure wall_self, wall_base, cpu_self, cpu_base, rss_self, rss_base;
  // This binary's own phases (render --timings): decode, estimate, render,
  // quantise, encode; wall ms.
  std::vector<std::pair<std::string, Measure>> phases;
  Measure compute_base;  // the baseline's "rendered in" (estimate + render)
};

// The viewer (lfview shot, headless, 960x600) from a parameter change to
// the first frame that shows it.
struct ViewerRow {
  std::string tab, change;
  Measure self, base;
};

// Peak memory of `lfview render FILE --algo ssp` per input format.
struct MemoryRow {
  std::string format;
  double input_mb = 0, output_mb = 0;  // decoded samples, rendered samples
  Measure rss_self, rss_base;
};

struct SpeedReport {
  std::string scene, baseline;  // baseline: the other binary's path, or empty
  int width = 0, height = 0, channels = 0, repeats = 0, process_repeats = 0;
  double input_mb = 0;  // the light field's samples
  std::vector<KernelRow> kernels;
  EstimateRow estimate;
  ProcessRow render_db, render_db_1_thread, info;
  std::vector<ViewerRow> viewer;
  std::vector<MemoryRow> memory;
  // Each binary's own footprint, loading no image: the peak of `lfview
  // --version` (not of `info`, which an older build decodes whole).
  Measure footprint_self, footprint_base;
  std::vector<std::string> notes;
  double seconds = 0;
};

SpeedReport run_speed(const SpeedOptions& options);

// The in-process rows (kernels and estimator) on the generated light field;
// `truth` is its true patch-size map (DM and DB render from it).
void run_speed_kernels(const lf::LightField& lf, const lf::DisparityMap& truth,
                       const SpeedOptions& o, SpeedReport& report);

// The inputs of the process rows: the light field in every format lfview
// reads (thesis.png, .bmp, .tga, .tif, .jpg) and its true map (thesis-k.csv).
struct SpeedInputs {
  std::string dir, mi;               // mi: the --mi value
  std::vector<std::string> formats;  // "png", "bmp", ...
  std::string path(const std::string& format) const { return dir + "/thesis." + format; }
  std::string kmap() const { return dir + "/thesis-k.csv"; }
};
SpeedInputs write_speed_inputs(const lf::LightField& lf, const lf::DisparityMap& truth,
                               const std::string& dir);

// The process rows on those inputs (the kernels' CLI times into report.kernels).
void run_speed_processes(const SpeedInputs& in, const SpeedOptions& o, SpeedReport& report);

// bench-speed.csv and the speed section of bench.md.
std::string speed_csv(const SpeedReport& report);
std::string speed_markdown(const SpeedReport& report);

}  // namespace lfapp::bench
