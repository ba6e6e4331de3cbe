// The speed group's in-process rows: every kernel into a fresh float image
// (lf::render, as the issue measured) and straight into a fresh 8-bit image
// (what `lfview render` writes), each call followed by copies of the bytes it
// must move; the floor is the fastest of those copies (at least
// kFloorCopies), so kernel and floor see the same machine state. Then the
// float rendering on one thread, for the parallel speed-up.
#include <tbb/global_control.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>

#include "bench/bench.hpp"
#include "bench/speed.hpp"
#include "bench/traffic.hpp"

namespace lfapp::bench {
namespace {

// The kernels of the table: SSP and SSPB at every planned patch size
// (SSPB with the default and a wide window), DM and DB from the true map.
std::vector<KernelRow> kernel_cases(const lf::synth::Scene& scene,
                                    const std::shared_ptr<const lf::DisparityMap>& truth) {
  using lf::Algorithm;
  std::vector<KernelRow> rows;
  for (const Case& c :
       plan(scene, Mode::Quick, {Algorithm::SSP, Algorithm::SSPB, Algorithm::DM, Algorithm::DB})) {
    const bool all_in_focus =
        c.settings.algorithm == Algorithm::DM || c.settings.algorithm == Algorithm::DB;
    if (all_in_focus && c.map != MapSource::Truth) continue;
    if (c.settings.subpixel) continue;  // the rows are the spec's integer-K kernels
    KernelRow r;
    r.algorithm = lf::algorithm_name(c.settings.algorithm);
    r.params = c.params;
    r.settings = c.settings;
    if (all_in_focus) r.settings.disparity = truth;
    rows.push_back(r);
  }
  return rows;
}

template <class F>
std::vector<double> times_of(int n, F&& f) {
  std::vector<double> t;
  for (int k = 0; k < n; ++k) {
    const auto t0 = Clock::now();
    f();
    t.push_back(elapsed_ms(t0));
  }
  return t;
}

}  // namespace

Measure measure(const std::vector<double>& values) {
  return {summarize(values), int(values.size())};
}

void run_speed_kernels(const lf::LightField& lf, const lf::DisparityMap& truth,
                       const SpeedOptions& o, SpeedReport& rep) {
  const lf::synth::Scene scene = lf::synth::make_preset("portrait", o.size);
  const auto truth_map = std::make_shared<const lf::DisparityMap>(truth);
  const int bits = lf.image.bits();
  const int copies_per_call = (kFloorCopies + o.repeats - 1) / o.repeats;  // >= kFloorCopies
  for (KernelRow& r : rep.kernels = kernel_cases(scene, truth_map)) {
    // Each call followed by copies of the bytes it moved, so that call and
    // floor see the same machine; the floor is the fastest copy.
    auto interleaved = [&](auto&& call, size_t read, size_t write, double& floor_ms) {
      call();  // warm-up (and validation)
      copy_once_ms(read, write);
      std::vector<double> times, floor;
      for (int k = 0; k < o.repeats; ++k) {
        const auto t0 = Clock::now();
        call();
        times.push_back(elapsed_ms(t0));
        for (int c = 0; c < copies_per_call; ++c) floor.push_back(copy_once_ms(read, write));
      }
      floor_ms = *std::min_element(floor.begin(), floor.end());
      return measure(times);
    };
    lf::ImageF out = lf::render(lf, r.settings);
    const Traffic tr = traffic(lf, r.settings, r.settings.disparity.get(), out);
    r.read_mb = tr.read_bytes / 1048576.0, r.write_mb = tr.write_bytes / 1048576.0;
    auto render_float = [&] {
      out = lf::ImageF();  // the last call's output is not this call's
      out = lf::render(lf, r.settings);
    };
    r.time = interleaved(render_float, tr.read_bytes, tr.write_bytes, r.floor_ms);
    lf::Image out8;
    const size_t write8 = out.pixels.size() * size_t(bits / 8);
    r.write_u8_mb = write8 / 1048576.0;
    r.time_u8 = interleaved(
        [&] {
          out8 = lf::Image();
          out8 = lf::render_image(lf, r.settings, bits);
        },
        tr.read_bytes, write8, r.floor_u8_ms);
    {
      const tbb::global_control one(tbb::global_control::max_allowed_parallelism, 1);
      r.time_1_thread = measure(times_of(o.repeats, render_float));
    }
    if (o.progress)
      std::fprintf(stderr,
                   "bench: speed %-4s %-22s %8.2f ms (+-%3.0f%%)  floor %6.2f ms  x%.2f vs floor  "
                   "(8-bit x%.2f)  x%.2f on 2 threads\n",
                   r.algorithm.c_str(), r.params.c_str(), r.time.t.median, r.time.t.spread_pct,
                   r.floor_ms, r.vs_floor(), r.u8_vs_floor(), r.speedup());
  }

  const lf::DisparityParams p;    // the defaults: the thesis's method
  lf::estimate_disparity(lf, p);  // warm-up
  rep.estimate.time = measure(times_of(o.repeats, [&] { lf::estimate_disparity(lf, p); }));
  {
    const tbb::global_control one(tbb::global_control::max_allowed_parallelism, 1);
    rep.estimate.time_1_thread =
        measure(times_of(o.repeats, [&] { lf::estimate_disparity(lf, p); }));
  }
  if (o.progress)
    std::fprintf(stderr, "bench: speed estimate %8.2f ms (+-%3.0f%%)  x%.2f on 2 threads\n",
                 rep.estimate.time.t.median, rep.estimate.time.t.spread_pct,
                 rep.estimate.time_1_thread.t.median / rep.estimate.time.t.median);
}

}  // namespace lfapp::bench
