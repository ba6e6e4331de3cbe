// The bench loop: per scene, the estimator first (its maps feed DM and DB),
// then every rendering case: time the fast implementation, measure its peak
// memory, score it against the ground truth, and time the two yardsticks.
#include <cmath>
#include <cstdio>
#include <cstring>
#include <ctime>
#include <map>
#include <memory>
#include <set>

#include "bench/bench.hpp"
#include "bench/probe.hpp"
#include "bench/traffic.hpp"
#include "lfview/image/measures.hpp"
#include "lfview/render/reference.hpp"
#include "lfview/util/error.hpp"
#include "lfview/util/format.hpp"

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
  const uint8_t* s =
      src.bits() == 16 ? reinterpret_cast<const uint8_t*>(src.data16()) : src.data8();
  uint8_t* d =
      src.bits() == 16 ? reinterpret_cast<uint8_t*>(out.image.data16()) : out.image.data8();
  for (int y = 0; y < h; ++y) std::memcpy(d + y * row_bytes, s + y * src_stride, row_bytes);
  out.grid = lf::LensletGrid(w, h, g.spec());
  out.flip = lf.flip;
  return out;
}

std::string group_name(const lf::synth::Scene& s) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%gpx %dx%d", s.grid.pitch_x, s.rows, s.cols);
  return buf;
}

namespace {

using MapPtr = std::shared_ptr<const lf::DisparityMap>;

bool not_implemented(const lf::InputError& e) {
  return std::strstr(e.what(), "not implemented") != nullptr;
}

lf::DisparityMap crop_map(const lf::DisparityMap& k, int rows, int cols) {
  lf::DisparityMap out(std::min(rows, k.rows), std::min(cols, k.cols));
  const bool sub = !k.subpixel.empty();
  for (int i = 0; i < out.rows; ++i)
    for (int j = 0; j < out.cols; ++j) {
      out.at(i, j) = k.at(i, j);
      if (sub) out.subpixel.push_back(k.subpixel[size_t(i) * k.cols + j]);
    }
  return out;
}

// Median time, min/max and peak memory of `repeats` calls of f (after the
// caller's warm-up); f returns what it computed so that the result of the
// last call can be kept.
template <class F>
auto timed(int repeats, Timing& timing, double& peak_mb, F&& f, double* cpu_median_ms = nullptr) {
  std::vector<double> times, cpu;
  decltype(f()) result{};
  for (int k = 0; k < repeats; ++k) {
    result = {};  // the previous result is not part of this call's memory
    PeakMemory mem;
    mem.start();
    const std::clock_t c0 = std::clock();  // the process's CPU time, every thread
    const auto t0 = Clock::now();
    result = f();
    times.push_back(elapsed_ms(t0));
    cpu.push_back(1000.0 * double(std::clock() - c0) / CLOCKS_PER_SEC);
    peak_mb = std::max(peak_mb, mem.stop_mb());
  }
  timing = summarize(times);
  if (cpu_median_ms) *cpu_median_ms = summarize(cpu).median;
  return result;
}

// The reference on a small crop, timed (once if slow, else the median of 3).
template <class F>
double reference_ms(F&& f) {
  std::vector<double> times;
  for (int k = 0; k < 3; ++k) {
    const auto t0 = Clock::now();
    f();
    times.push_back(elapsed_ms(t0));
    if (times.back() > 300) break;
  }
  return summarize(times).median;
}

// Share of the textured MIs whose sub-pixel K (K where there is none) lies
// within `tolerance` of the unrounded true K.
double subpixel_within(const lf::DisparityMap& map, const lf::synth::GroundTruth& truth,
                       double tolerance) {
  int textured = 0, within = 0;
  for (size_t q = 0; q < map.k.size(); ++q) {
    if (!truth.textured[q]) continue;
    const double k = map.subpixel.empty() ? map.k[q] : map.subpixel[q];
    ++textured, within += std::abs(k - truth.k_real[q]) <= tolerance;
  }
  return textured ? double(within) / textured : NAN;
}

// A robust variant's map against the default robust map of the same scene.
void compare_with(EstimateRun& e, const lf::DisparityMap& map, const lf::DisparityMap& base) {
  e.k_differs = 0;
  for (size_t q = 0; q < map.k.size(); ++q) {
    e.k_differs += map.k[q] != base.k[q];
    e.subpixel_change = std::max(e.subpixel_change, std::abs(map.subpixel[q] - base.subpixel[q]));
    e.confidence_change =
        std::max(e.confidence_change, std::abs(map.confidence[q] - base.confidence[q]));
  }
}

EstimateRun run_estimator(const SceneEntry& se, const lf::synth::SynthResult& synth,
                          const EstimatorSetting& setting, const Options& o,
                          lf::DisparityMap& map) {
  EstimateRun e;
  e.scene = se.name, e.group = group_name(se.scene), e.params = setting.label();
  lf::DisparityParams p;
  p.alpha = setting.alpha;
  p.method = setting.method;
  p.search = setting.search;
  p.skip_textureless = setting.skip_textureless;
  map = lf::estimate_disparity(synth.lf, p);  // warm-up and validation
  Timing t;
  map = timed(
      o.repeats, t, e.peak_mb, [&] { return lf::estimate_disparity(synth.lf, p); }, &e.cpu_ms);
  e.repeats = o.repeats;
  e.time_median_ms = t.median, e.time_min_ms = t.min, e.time_max_ms = t.max,
  e.spread_pct = t.spread_pct;
  const lf::PatchSizeAccuracy a =
      lf::patch_size_accuracy(map.k, synth.truth.k, synth.truth.textured);
  e.exact_textured = a.exact_textured, e.mae_textured = a.mae_textured;
  e.exact_all = a.exact_all, e.mae_all = a.mae_all, e.textured = a.textured, e.total = a.total;
  e.subpixel_within = subpixel_within(map, synth.truth, 0.25);
  e.search_lo = map.search_lo, e.search_hi = map.search_hi, e.textureless = map.textureless;
  const lf::LightField crop = crop_light_field(synth.lf, o.ref_rows, o.ref_cols);
  lf::DisparityMap ref;
  e.ref_crop_ms = reference_ms([&] { ref = lf::reference::estimate_disparity(crop, p); });
  e.ref_scaled_ms = e.ref_crop_ms * double(map.k.size()) / double(ref.k.size());
  e.vs_reference = e.ref_scaled_ms / std::max(e.time_median_ms, 1e-6);
  const lf::DisparityMap fast = lf::estimate_disparity(crop, p);
  size_t equal = 0;
  for (size_t m = 0; m < ref.k.size(); ++m) equal += fast.k[m] == ref.k[m];
  e.ref_agree = double(equal) / double(ref.k.size());
  const Traffic tr = estimator_traffic(synth.lf, p);
  e.floor_read_mb = tr.read_bytes / 1048576.0, e.floor_write_mb = tr.write_bytes / 1048576.0;
  e.floor_ms = memory_floor_ms(tr.read_bytes, tr.write_bytes);
  e.vs_floor = e.time_median_ms / std::max(e.floor_ms, 1e-6);
  return e;
}

// The central quarter of the grid rendered on its own, timed, and compared
// with the same cells of the whole rendering `whole`.
RegionRun run_region(const SceneEntry& se, const lf::LightField& lf, lf::RenderSettings s,
                     const lf::ImageF& whole, const Run& run, const Options& o) {
  const lf::LensletGrid& g = lf.grid;
  s.region = {g.rows() / 4, g.cols() / 4, std::max(1, g.rows() / 2), std::max(1, g.cols() / 2)};
  RegionRun r;
  r.scene = se.name, r.algorithm = run.algorithm, r.params = run.params;
  r.region = std::to_string(s.region.row) + "," + std::to_string(s.region.col) + "," +
             std::to_string(s.region.rows) + "," + std::to_string(s.region.cols);
  r.whole_ms = run.time_median_ms;
  lf::ImageF part = lf::render(lf, s);  // warm-up
  Timing t;
  double peak = 0;
  part = timed(o.repeats, t, peak, [&] { return lf::render(lf, s); });
  r.region_ms = t.median;
  const int M = whole.width / g.cols();
  r.byte_equal = part.width == s.region.cols * M && part.height == s.region.rows * M;
  for (int y = 0; r.byte_equal && y < part.height; ++y)
    for (int x = 0; r.byte_equal && x < part.width; ++x)
      for (int ch = 0; ch < part.channels; ++ch)
        if (part.at(x, y, ch) != whole.at(s.region.col * M + x, s.region.row * M + y, ch)) {
          r.byte_equal = false;
          break;
        }
  return r;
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
      std::fprintf(stderr, "lfview bench: scene %s (%s, %dx%d px) generated in %.0f ms\n",
                   se.name.c_str(), group_name(se.scene).c_str(), synth.lf.image.width(),
                   synth.lf.image.height(), elapsed_ms(t_gen));
    const std::vector<Case> cases = plan(se.scene, o.mode, o.algorithms);

    // The estimator, at every alpha a case needs (and the grid's alphas).
    std::map<std::string, MapPtr> maps;  // by EstimatorSetting::label()
    const auto truth_map = std::make_shared<lf::DisparityMap>(se.scene.rows, se.scene.cols);
    truth_map->k = synth.truth.k;
    truth_map->subpixel = synth.truth.k_real;  // for the sub-pixel renderings
    bool needs_maps = false;
    for (const Case& c : cases) needs_maps |= c.map != MapSource::None;
    if (needs_maps)
      for (const EstimatorSetting& setting : estimator_settings(o.mode)) {
        lf::DisparityMap map;
        try {
          rep.estimates.push_back(run_estimator(se, synth, setting, o, map));
        } catch (const lf::InputError& e) {
          rep.notes.push_back(se.name + " estimator " + setting.label() + ": skipped (" + e.what() +
                              ")");
          continue;
        }
        EstimateRun& e = rep.estimates.back();
        if (setting.method == lf::DisparityMethod::Robust && !setting.is_default_robust() &&
            maps.count("robust"))
          compare_with(e, map, *maps.at("robust"));
        if (o.progress)
          std::fprintf(
              stderr,
              "lfview bench: %-10s est  %-22s %8.2f ms (+-%3.0f%%)  K exact %5.1f%% of textured  "
              "x%.0f vs ref"
              "  x%.1f vs floor\n",
              se.name.c_str(), e.params.c_str(), e.time_median_ms, e.spread_pct,
              100 * e.exact_textured, e.vs_reference, e.vs_floor);
        maps[setting.label()] = std::make_shared<const lf::DisparityMap>(std::move(map));
      }

    std::map<int, lf::ImageF> truth;  // interior of the all-in-focus image, per scale
    auto truth_at = [&](int scale) -> const lf::ImageF& {
      auto it = truth.find(scale);
      if (it == truth.end())
        it = truth
                 .emplace(scale,
                          lf::interior(lf::synth::render_all_in_focus(se.scene, scale), scale))
                 .first;
      return it->second;
    };
    for (const Case& proto : cases) {
      const std::string algo = lf::algorithm_name(proto.settings.algorithm);
      if (unavailable.count(algo)) continue;
      Case c = proto;
      if (c.map == MapSource::Truth) c.settings.disparity = truth_map;
      if (c.map == MapSource::Estimate) {
        const std::string key = estimator_setting(c.settings).label();
        if (!maps.count(key)) continue;  // its estimate was skipped (noted)
        c.settings.disparity = maps.at(key);
      }
      Run run;
      run.scene = se.name, run.group = group_name(se.scene), run.algorithm = algo,
      run.params = c.params;
      lf::ImageF out;
      try {
        out = lf::render(synth.lf, c.settings);  // warm-up, and validation
      } catch (const lf::InputError& e) {
        if (not_implemented(e)) {
          unavailable.insert(algo);
          rep.notes.push_back(algo + ": skipped, not implemented in this build (" + e.what() + ")");
        } else {
          rep.notes.push_back(se.name + " " + algo + " " + c.params + ": skipped (" + e.what() +
                              ")");
        }
        continue;
      }
      Timing t;
      out = timed(o.repeats, t, run.peak_mb, [&] { return lf::render(synth.lf, c.settings); });
      run.repeats = o.repeats;
      run.time_median_ms = t.median, run.time_min_ms = t.min, run.time_max_ms = t.max,
      run.spread_pct = t.spread_pct;
      run.out_width = out.width, run.out_height = out.height;
      run.scale = out.width / se.scene.cols;
      const lf::ImageF inner = lf::interior(out, run.scale);
      run.psnr = lf::psnr(inner, truth_at(run.scale));
      run.ssim = lf::ssim(inner, truth_at(run.scale));
      const int M = run.common_scale = lf::synth::max_patch(se.scene);
      const lf::ImageF common =
          run.scale == M
              ? inner
              : lf::interior(lf::resize_bilinear(out, se.scene.cols * M, se.scene.rows * M), M);
      run.psnr_common = lf::psnr(common, truth_at(M));
      run.ssim_common = lf::ssim(common, truth_at(M));

      // Yardstick 1: the reference on a crop (DM/DB from the same map, cropped).
      const lf::LightField crop = crop_light_field(synth.lf, o.ref_rows, o.ref_cols);
      lf::RenderSettings cs = c.settings;
      if (cs.disparity)
        cs.disparity = std::make_shared<const lf::DisparityMap>(
            crop_map(*cs.disparity, o.ref_rows, o.ref_cols));
      lf::ImageF ref;
      run.ref_crop_ms =
          reference_ms([&] { ref = lf::render(crop, cs, lf::Implementation::Reference); });
      run.ref_scaled_ms = run.ref_crop_ms * double(out.pixels.size()) / double(ref.pixels.size());
      run.vs_reference = run.ref_scaled_ms / std::max(run.time_median_ms, 1e-6);
      run.ref_max_diff = lf::max_abs_difference(lf::render(crop, cs), ref);
      // Yardstick 2: the memory floor.
      const Traffic tr = traffic(synth.lf, c.settings, c.settings.disparity.get(), out);
      run.floor_read_mb = tr.read_bytes / 1048576.0,
      run.floor_write_mb = tr.write_bytes / 1048576.0;
      run.floor_ms = memory_floor_ms(tr.read_bytes, tr.write_bytes);
      run.vs_floor = run.time_median_ms / std::max(run.floor_ms, 1e-6);
      if (o.progress)
        std::fprintf(
            stderr,
            "lfview bench: %-10s %-4s %-22s %8.2f ms (+-%3.0f%%)  %6.2f dB (%5.2f at M)  x%.0f "
            "vs ref  x%.1f vs floor\n",
            se.name.c_str(), algo.c_str(), c.params.c_str(), run.time_median_ms, run.spread_pct,
            run.psnr, run.psnr_common, run.vs_reference, run.vs_floor);
      rep.runs.push_back(run);
      if (run.params == "robust" || run.params == "robust wsp=2")
        rep.regions.push_back(run_region(se, synth.lf, c.settings, out, run, o));
    }
  }
  if (o.speed) {
    rep.speed = run_speed(o.speed_options);
    rep.has_speed = true;
  }
  if (o.design_seeds > 0) {
    const auto t_designs = Clock::now();
    rep.designs =
        run_designs(lf::analysis::kDesignTruth, o.design_trials, o.design_seeds, /*first_seed=*/1);
    if (o.progress)
      std::fprintf(stderr, "bench: designs (adaptive, random, full) over %d seeds in %.0f ms\n",
                   o.design_seeds, elapsed_ms(t_designs));
  }
  rep.total_seconds = elapsed_ms(t_start) / 1000.0;
  return rep;
}

}  // namespace lfapp::bench
