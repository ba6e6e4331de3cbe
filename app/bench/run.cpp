// The bench loop: for each scene and case, time the fast implementation,
// measure its peak memory, score it against the ground truth, and time the
// two yardsticks.
#include <cmath>
#include <cstdio>
#include <cstring>
#include <map>
#include <set>

#include "bench/bench.hpp"
#include "bench/probe.hpp"
#include "bench/traffic.hpp"
#include "lfview/error.hpp"
#include "lfview/measures.hpp"

namespace lfapp::bench {

lf::LightField crop_light_field(const lf::LightField& lf, int rows, int cols) {
  const lf::LensletGrid& g = lf.grid;
  rows = std::min(rows, g.rows());
  cols = std::min(cols, g.cols());
  const int w = g.mi_left(cols - 1) + g.mi_width(), h = g.mi_top(rows - 1) + g.mi_height();
  const lf::Image& src = lf.image;
  lf::LightField out;
  out.image = lf::Image(w, h, src.channels(), src.bits());
  const size_t bps = src.bits() / 8, row_bytes = size_t(w) * src.channels() * bps;
  const size_t src_stride = size_t(src.width()) * src.channels() * bps;
  const uint8_t* s = src.bits() == 16 ? reinterpret_cast<const uint8_t*>(src.data16()) : src.data8();
  uint8_t* d = src.bits() == 16 ? reinterpret_cast<uint8_t*>(out.image.data16()) : out.image.data8();
  for (int y = 0; y < h; ++y) std::memcpy(d + y * row_bytes, s + y * src_stride, row_bytes);
  out.grid = lf::LensletGrid(w, h, g.spec());
  return out;
}

std::string group_name(const lf::synth::Scene& s) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%gpx %dx%d", s.grid.pitch_x, s.rows, s.cols);
  return buf;
}

namespace {

bool not_implemented(const lf::InputError& e) { return std::strstr(e.what(), "not implemented") != nullptr; }

// The reference on a small crop, scaled to the full output per output pixel,
// and how far the fast path is from it there.
void reference_yardstick(const lf::LightField& lf, const Case& c, const Options& o, const lf::ImageF& full, Run& run) {
  const lf::LightField crop = crop_light_field(lf, o.ref_rows, o.ref_cols);
  std::vector<double> times;
  lf::ImageF ref;
  for (int k = 0; k < 3; ++k) {
    const auto t0 = Clock::now();
    ref = lf::render(crop, c.settings, lf::Implementation::Reference);
    times.push_back(elapsed_ms(t0));
    if (times.back() > 300) break;  // slow enough to time once
  }
  run.ref_crop_ms = summarize(times).median;
  const double scale = double(full.width) * full.height / (double(ref.width) * ref.height);
  run.ref_scaled_ms = run.ref_crop_ms * scale;
  run.ref_max_diff = lf::max_abs_difference(lf::render(crop, c.settings), ref);
}

}  // namespace

Report run_bench(const Options& o) {
  Report rep;
  rep.mode = o.mode;
  rep.machine = machine_description();
  rep.memory_method = PeakMemory::method();
  rep.repeats = o.repeats;
  const auto t_start = Clock::now();
  std::set<std::string> unavailable;
  for (const SceneEntry& se : o.scenes) {
    const auto t_gen = Clock::now();
    const lf::synth::SynthResult synth = lf::synth::generate(se.scene);
    if (o.progress)
      std::fprintf(stderr, "bench: scene %s (%s, %dx%d px) generated in %.0f ms\n", se.name.c_str(),
                   group_name(se.scene).c_str(), synth.lf.image.width(), synth.lf.image.height(), elapsed_ms(t_gen));
    std::map<int, lf::ImageF> truth;  // interior of the all-in-focus image, per scale
    const std::vector<Case> cases = plan(se.scene, o.mode, o.algorithms);
    for (const Case& c : cases) {
      const std::string algo = lf::algorithm_name(c.settings.algorithm);
      if (unavailable.count(algo)) continue;
      Run run;
      run.scene = se.name;
      run.group = group_name(se.scene);
      run.algorithm = algo;
      run.params = c.params;
      lf::ImageF out;
      try {
        out = lf::render(synth.lf, c.settings);  // warm-up, and validation
      } catch (const lf::InputError& e) {
        if (not_implemented(e)) {
          unavailable.insert(algo);
          rep.notes.push_back(algo + ": skipped, not implemented in this build (" + e.what() + ")");
        } else {
          rep.notes.push_back(se.name + " " + algo + " " + c.params + ": skipped (" + e.what() + ")");
        }
        continue;
      }
      std::vector<double> times;
      for (int k = 0; k < o.repeats; ++k) {
        out = lf::ImageF();  // the previous output is not part of this run's memory
        PeakMemory mem;
        mem.start();
        const auto t0 = Clock::now();
        out = lf::render(synth.lf, c.settings);
        times.push_back(elapsed_ms(t0));
        run.peak_mb = std::max(run.peak_mb, mem.stop_mb());
      }
      const Timing t = summarize(times);
      run.repeats = o.repeats;
      run.time_median_ms = t.median, run.time_min_ms = t.min, run.time_max_ms = t.max, run.spread_pct = t.spread_pct;
      run.out_width = out.width, run.out_height = out.height;
      run.scale = out.width / se.scene.cols;
      auto it = truth.find(run.scale);
      if (it == truth.end())
        it = truth.emplace(run.scale, lf::interior(lf::synth::render_all_in_focus(se.scene, run.scale), run.scale)).first;
      const lf::ImageF inner = lf::interior(out, run.scale);
      run.psnr = lf::psnr(inner, it->second);
      run.ssim = lf::ssim(inner, it->second);
      run.common_scale = lf::synth::max_patch(se.scene);
      const int M = run.common_scale;
      if (!truth.count(M))
        truth.emplace(M, lf::interior(lf::synth::render_all_in_focus(se.scene, M), M));
      const lf::ImageF common =
          run.scale == M ? inner : lf::interior(lf::resize_bilinear(out, se.scene.cols * M, se.scene.rows * M), M);
      run.psnr_common = lf::psnr(common, truth.at(M));
      run.ssim_common = lf::ssim(common, truth.at(M));
      reference_yardstick(synth.lf, c, o, out, run);
      run.vs_reference = run.ref_scaled_ms / std::max(run.time_median_ms, 1e-6);
      const Traffic tr = traffic(synth.lf, c.settings, synth.truth, out);
      run.floor_read_mb = tr.read_bytes / 1048576.0, run.floor_write_mb = tr.write_bytes / 1048576.0;
      run.floor_ms = memory_floor_ms(tr.read_bytes, tr.write_bytes);
      run.vs_floor = run.time_median_ms / std::max(run.floor_ms, 1e-6);
      if (o.progress)
        std::fprintf(stderr, "bench: %-10s %-4s %-22s %8.2f ms (+-%3.0f%%)  %6.2f dB (%5.2f at M)  x%.0f vs ref  x%.1f vs floor\n",
                     se.name.c_str(), algo.c_str(), c.params.c_str(), run.time_median_ms, run.spread_pct, run.psnr,
                     run.psnr_common, run.vs_reference, run.vs_floor);
      rep.runs.push_back(run);
    }
  }
  rep.total_seconds = elapsed_ms(t_start) / 1000.0;
  return rep;
}

}  // namespace lfapp::bench
