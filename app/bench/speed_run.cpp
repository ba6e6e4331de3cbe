// The speed group, in order: the thesis-size portrait generated, written in
// every input format, then the in-process rows and the process rows.
#include <cstdio>
#include <filesystem>

#include "bench/bench.hpp"
#include "bench/speed.hpp"

namespace lfapp::bench {

SpeedReport run_speed(const SpeedOptions& o) {
  const auto t0 = Clock::now();
  SpeedReport rep;
  rep.repeats = o.repeats, rep.process_repeats = o.process_repeats;
  const lf::synth::Scene scene = lf::synth::make_preset("portrait", o.size);
  rep.scene = "portrait " + group_name(scene);
  const lf::synth::SynthResult synth = lf::synth::generate(scene);
  const lf::Image& im = synth.lf.image;
  rep.width = im.width(), rep.height = im.height(), rep.channels = im.channels();
  rep.input_mb = im.byte_size() / 1048576.0;
  lf::DisparityMap truth(scene.rows, scene.cols);
  truth.k = synth.truth.k;
  if (o.progress)
    std::fprintf(stderr, "bench: speed: %s (%dx%d px) generated in %.0f ms\n", rep.scene.c_str(),
                 rep.width, rep.height, elapsed_ms(t0));
  std::filesystem::create_directories(o.work_dir);
  const SpeedInputs in = write_speed_inputs(synth.lf, truth, o.work_dir);
  run_speed_kernels(synth.lf, truth, o, rep);
  run_speed_processes(in, o, rep);
  rep.seconds = elapsed_ms(t0) / 1000.0;
  return rep;
}

}  // namespace lfapp::bench
