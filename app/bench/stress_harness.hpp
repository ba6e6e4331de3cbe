#pragma once
// The harness of `lfview bench --stress`: scenes generated once, every run
// checked for NaN/Inf, scored against the ground truth and compared with the
// reference implementation on a crop.
#include <cmath>
#include <map>
#include <set>
#include <string>
#include <vector>

#include "bench/bench.hpp"
#include "lfview/image/measures.hpp"

namespace lfapp::bench::stress {

struct Row {
  std::string sweep, scene, algorithm, params;
  long nan = 0, inf = 0;
  double min = 0, max = 0, psnr = 0, ssim = 0, ref_diff = 0;
  double limit_diff = NAN;  // sigma -> 0: the distance to SSP with the same patch size
};

struct StressScene {
  std::string name;
  lf::synth::Scene scene;
  lf::synth::SynthResult synth;
  std::map<int, lf::ImageF> truth;  // interior per scale
};

struct EstRow {
  std::string sweep, scene, params;
  lf::PatchSizeAccuracy accuracy;
  long out_of_range = 0;
  double ref_agree = 0;
};

class Stress {
 public:
  explicit Stress(const Options& o) : o_(o) {}
  // The scene under this name, generated on first use.
  StressScene& scene(const std::string& name, const lf::synth::Scene& s);
  // Renders, checks and scores one case; false when the case was skipped
  // (noted). `limit`: an image the output should tend to (recorded as limit_diff).
  bool run(const std::string& sweep, StressScene& sc, const lf::RenderSettings& s,
           const std::string& params, const lf::ImageF* limit = nullptr);
  // The estimator: accuracy against K_true, range, agreement with the reference.
  void estimate(const std::string& sweep, StressScene& sc, double alpha);

  std::vector<Row> rows;
  std::vector<EstRow> estimates;
  std::vector<std::string> notes;

 private:
  const Options& o_;
  std::map<std::string, StressScene> scenes_;
  std::set<std::string> unavailable_;
};

// stress.md and stress.csv in the output folder; returns the Markdown.
struct StressSummary {
  lf::synth::PresetSize size;
  int front = 0;
  double seconds = 0;
  long nan = 0, inf = 0, out_of_range = 0;
};
std::string write_stress_report(const Stress& st, const StressSummary& sum, const Options& o);

}  // namespace lfapp::bench::stress
