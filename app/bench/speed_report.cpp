// The speed group's report: the table (baseline, this build, target,
// met), then the rows it sums up; and bench-speed.csv, one line per measured
// quantity and binary.
#include <algorithm>
#include <cmath>
#include <functional>
#include <sstream>

#include "bench/report_parts.hpp"
#include "bench/speed.hpp"

namespace lfapp::bench {
namespace {

using report::fixed;
using report::num;

// Targets (issue 12): vs floor per algorithm, the viewer's latency.
constexpr double kSspFloor = 2, kSspbFloor = 4, kDmFloor = 4, kDbFloor = 8;
constexpr double kFrameMs = 1000.0 / 60, kDbFrameMs = 50, kProcessSpeedup = 3, kMemoryRatio = 1.3;
// "No slower": within this share of the baseline's median (run-to-run noise).
constexpr double kNoSlower = 1.05;

// Three significant digits, or `decimals` fixed ones (0: whole numbers).
std::string med(const Measure& m, int decimals = -1) {
  if (!m.n) return "-";
  return decimals < 0 ? num(m.t.median) : fixed(m.t.median, decimals);
}
// "12.3 (11.9-13.0)": median and range.
std::string med_range(const Measure& m, int decimals = -1) {
  if (!m.n) return "-";
  auto f = [&](double v) { return decimals < 0 ? num(v) : fixed(v, decimals); };
  return f(m.t.median) + " (" + f(m.t.min) + "-" + f(m.t.max) + ")";
}
std::string yes_no(bool met) {
  return met ? "yes" : "**no**";
}

// The range of f over the kernel rows of one algorithm; {NaN, NaN} if none.
std::pair<double, double> range(const SpeedReport& rep, const std::string& algo,
                                const std::function<double(const KernelRow&)>& f) {
  double lo = NAN, hi = NAN;
  for (const KernelRow& r : rep.kernels)
    if (r.algorithm == algo) {
      const double v = f(r);
      if (!std::isfinite(v)) continue;
      lo = std::isnan(lo) ? v : std::min(lo, v);
      hi = std::isnan(hi) ? v : std::max(hi, v);
    }
  return {lo, hi};
}
std::string range_text(std::pair<double, double> r, int decimals, const char* unit) {
  if (std::isnan(r.first)) return "-";
  if (fixed(r.first, decimals) == fixed(r.second, decimals)) return fixed(r.first, decimals) + unit;
  return fixed(r.first, decimals) + "-" + fixed(r.second, decimals) + unit;
}

// Peak memory beyond the binary's own footprint (the peak of `--version`)
// over the input's and output's samples.
double memory_ratio(const Measure& peak, const Measure& footprint, const MemoryRow& m) {
  if (!peak.n) return NAN;
  return (peak.t.median - (footprint.n ? footprint.t.median : 0)) / (m.input_mb + m.output_mb);
}

double base_vs_floor(const KernelRow& r) {
  return r.cli_base.n ? r.cli_base.t.median / r.floor_ms : NAN;
}

void summary(std::ostringstream& md, const SpeedReport& rep) {
  const bool base = !rep.baseline.empty();
  md << "| | baseline | this build | target | met |\n|---|---|---|---|:-:|\n";
  auto kernel_row = [&](const char* label, const char* algo, double target) {
    const auto self = range(rep, algo, [](const KernelRow& r) { return r.vs_floor(); });
    const auto ms = range(rep, algo, [](const KernelRow& r) { return r.time.t.median; });
    const auto b = range(rep, algo, base_vs_floor);
    const auto bms = range(
        rep, algo, [](const KernelRow& r) { return r.cli_base.n ? r.cli_base.t.median : NAN; });
    if (std::isnan(self.first)) return;
    md << "| " << label << " vs floor | "
       << (base ? range_text(b, 1, "x") + " (" + range_text(bms, 0, " ms") + ")" : "-") << " | "
       << range_text(self, 1, "x") << " (" << range_text(ms, 0, " ms") << ") | within "
       << fixed(target, 0) << "x | " << yes_no(self.second <= target) << " |\n";
  };
  kernel_row("SSP (PS 15-23)", "ssp", kSspFloor);
  kernel_row("SSPB (PS 15-23, default and wide WS)", "sspb", kSspbFloor);
  kernel_row("DM from a known K map", "dm", kDmFloor);
  kernel_row("DB from a known K map", "db", kDbFloor);
  const EstimateRow& e = rep.estimate;
  if (e.cli_self.n) {
    const bool faster = !e.cli_base.n || e.cli_self.t.median <= kNoSlower * e.cli_base.t.median;
    md << "| estimation (`lfview depth`) | " << (base ? med(e.cli_base) + " ms" : "-") << " | "
       << med(e.cli_self) << " ms"
       << (e.compared ? e.identical ? ", map identical" : ", map DIFFERS" : "")
       << " | no slower, map identical | " << yes_no(faster && (!e.compared || e.identical))
       << " |\n";
  }
  const ProcessRow& p = rep.render_db;
  if (p.wall_self.n) {
    std::string phases;
    for (const auto& [name, m] : p.phases)
      phases += (phases.empty() ? "" : ", ") + name + " " + fixed(m.t.median, 0);
    const double speedup = p.wall_base.n ? p.wall_base.t.median / p.wall_self.t.median : NAN;
    md << "| `lfview render FILE.png --algo db` whole process | "
       << (base ? med(p.wall_base, 0) + " ms" : "-") << " | " << med(p.wall_self, 0) << " ms ("
       << phases << ")" << (base ? ", " + fixed(speedup, 2) + "x faster" : "")
       << " | at least 3x faster | " << (base ? yes_no(speedup >= kProcessSpeedup) : "-") << " |\n";
  }
  const ProcessRow& i = rep.info;
  if (i.wall_self.n)
    md << "| `lfview info FILE.png --mi` | "
       << (base ? med(i.wall_base, 0) + " ms, " + med(i.rss_base, 0) + " MB" : "-") << " | "
       << med(i.wall_self, 0) << " ms, " << med(i.rss_self, 0) << " MB | reads the header only | "
       << yes_no(i.rss_self.t.median < rep.input_mb / 4) << " |\n";
  for (const ViewerRow& v : rep.viewer) {
    const double target = v.tab == "db" ? kDbFrameMs : kFrameMs;
    md << "| viewer " << v.tab << " (" << v.change << "), change to frame | "
       << (base ? med(v.base) + " ms" : "-") << " | " << med(v.self) << " ms | median within "
       << fixed(target, 1) << " ms | " << yes_no(v.self.n && v.self.t.median <= target) << " |\n";
  }
  if (!rep.memory.empty()) {
    std::string self, b;
    double worst = 0;
    for (const MemoryRow& m : rep.memory) {
      const double s = memory_ratio(m.rss_self, rep.footprint_self, m),
                   r = memory_ratio(m.rss_base, rep.footprint_base, m);
      self += (self.empty() ? "" : ", ") + m.format + " " + fixed(s, 2) + "x";
      if (m.rss_base.n) b += (b.empty() ? "" : ", ") + m.format + " " + fixed(r, 2) + "x";
      worst = std::max(worst, s);
    }
    md << "| peak memory beyond the binary's footprint / (input + output) | " << (base ? b : "-")
       << " | " << self << " | every format within 1.3x | " << yes_no(worst <= kMemoryRatio)
       << " |\n";
  }
  {
    const auto s = [&](const char* algo) {
      return range_text(range(rep, algo, [](const KernelRow& r) { return r.speedup(); }), 2, "x");
    };
    const ProcessRow& one = rep.render_db_1_thread;
    md << "| speed-up of 2 threads over 1 | "
       << (base && one.wall_base.n && p.wall_base.n
               ? "render db " + fixed(one.wall_base.t.median / p.wall_base.t.median, 2) + "x"
               : "-")
       << " | SSP " << s("ssp") << ", SSPB " << s("sspb") << ", DM " << s("dm") << ", DB "
       << s("db") << ", estimate "
       << (e.time.n ? fixed(e.time_1_thread.t.median / e.time.t.median, 2) + "x" : "-")
       << (one.wall_self.n && p.wall_self.n
               ? ", render db " + fixed(one.wall_self.t.median / p.wall_self.t.median, 2) + "x"
               : "")
       << " | reported | - |\n";
  }
}

void details(std::ostringstream& md, const SpeedReport& rep) {
  md << "\nKernels in process, a fresh output per call: `lf::render`'s float image (time, vs "
        "floor: the table above) and straight into 8 bits (the CLI's storage). Each floor is the "
        "fastest of at least "
     << kFloorCopies
     << " two-thread copies of the bytes read and written, interleaved with the kernel's calls. "
        "`render ms` is what each binary's `lfview render --kmap` reports (\"rendered in\": "
        "this build straight into 8 bits; the baseline renders floats, its quantising after the "
        "timer), the baseline's over the float floor.\n\n";
  md << "| algorithm | params | read MB | write MB | floor ms | time ms (range) | vs floor | 1 "
        "thread ms | speed-up | 8-bit ms | 8-bit floor ms | 8-bit vs floor | render ms | "
        "baseline render ms | baseline vs floor |\n";
  md << "|---|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|\n";
  for (const KernelRow& r : rep.kernels)
    md << "| " << r.algorithm << " | " << r.params << " | " << fixed(r.read_mb, 1) << " | "
       << fixed(r.write_mb, 1) << " | " << num(r.floor_ms) << " | " << med_range(r.time) << " | "
       << fixed(r.vs_floor(), 2) << "x | " << med(r.time_1_thread) << " | " << fixed(r.speedup(), 2)
       << "x | " << med(r.time_u8) << " | " << num(r.floor_u8_ms) << " | "
       << fixed(r.u8_vs_floor(), 2) << "x | " << med(r.cli_self) << " | " << med(r.cli_base)
       << " | " << (r.cli_base.n ? fixed(base_vs_floor(r), 2) + "x" : "-") << " |\n";
  const EstimateRow& e = rep.estimate;
  md << "\nEstimator (thesis method, defaults): in process " << med_range(e.time) << " ms, one "
     << "thread " << med(e.time_1_thread) << " ms; `lfview depth` reports " << med_range(e.cli_self)
     << " ms" << (e.cli_base.n ? ", the baseline " + med_range(e.cli_base) + " ms" : "") << ".\n";
  md << "\n| process | binary | wall ms (range) | CPU ms | peak MB | phases (wall ms) |\n";
  md << "|---|---|---:|---:|---:|---|\n";
  for (const ProcessRow* p : {&rep.render_db, &rep.render_db_1_thread, &rep.info}) {
    if (!p->wall_self.n) continue;
    std::string phases;
    for (const auto& [name, m] : p->phases)
      phases += (phases.empty() ? "" : ", ") + name + " " + fixed(m.t.median, 1);
    md << "| " << p->name << " | this | " << med_range(p->wall_self, 0) << " | "
       << med(p->cpu_self, 0) << " | " << med(p->rss_self, 0) << " | " << phases << " |\n";
    if (p->wall_base.n)
      md << "| " << p->name << " | baseline | " << med_range(p->wall_base, 0) << " | "
         << med(p->cpu_base, 0) << " | " << med(p->rss_base, 0) << " | "
         << (p->compute_base.n ? "estimate + render " + fixed(p->compute_base.t.median, 1) : "")
         << " |\n";
  }
  md << "\n| viewer tab | change | change to frame ms, this (range) | baseline (range) |\n";
  md << "|---|---|---:|---:|\n";
  for (const ViewerRow& v : rep.viewer)
    md << "| " << v.tab << " | " << v.change << " | " << med_range(v.self) << " | "
       << med_range(v.base) << " |\n";
  md << "\nPeak memory of `lfview render FILE --algo ssp` (wait4's maximum resident set) less "
        "the binary's own footprint (the peak of `lfview --version`: "
     << med(rep.footprint_self, 0) << " MB this, " << med(rep.footprint_base, 0)
     << " MB baseline), over the samples of input and output.\n\n";
  md << "| input | samples MB | output MB | peak MB, this | x (in + out) | peak MB, baseline | x "
        "(in + out) |\n";
  md << "|---|---:|---:|---:|---:|---:|---:|\n";
  for (const MemoryRow& m : rep.memory)
    md << "| " << m.format << " | " << fixed(m.input_mb, 1) << " | " << fixed(m.output_mb, 1)
       << " | " << med(m.rss_self, 0) << " | "
       << fixed(memory_ratio(m.rss_self, rep.footprint_self, m), 2) << "x | " << med(m.rss_base, 0)
       << " | "
       << (m.rss_base.n ? fixed(memory_ratio(m.rss_base, rep.footprint_base, m), 2) + "x" : "-")
       << " |\n";
  if (!rep.notes.empty()) {
    md << "\n";
    for (const std::string& n : rep.notes) md << "- " << n << "\n";
  }
}

void csv_line(std::ostringstream& s, const std::string& section, const std::string& name,
              const std::string& quantity, const char* binary, const Measure& m) {
  if (!m.n) return;
  s << section << "," << name << "," << quantity << "," << binary << "," << num(m.t.median, 6)
    << "," << num(m.t.min, 6) << "," << num(m.t.max, 6) << "," << num(m.t.spread_pct, 4) << ","
    << m.n << "\n";
}

}  // namespace

std::string speed_markdown(const SpeedReport& rep) {
  std::ostringstream md;
  md << "## Speed: where the user waits (" << rep.scene << ", " << rep.width << "x" << rep.height
     << " px)\n\n";
  md << "Medians of " << rep.repeats << " in-process repetitions and of " << rep.process_repeats
     << " runs per process"
     << (rep.baseline.empty()
             ? ""
             : ", this binary and the baseline (" + rep.baseline + ") alternating run by run")
     << "; " << fixed(rep.seconds, 1) << " s in all.\n\n";
  summary(md, rep);
  details(md, rep);
  md << "\n";
  return md.str();
}

std::string speed_csv(const SpeedReport& rep) {
  std::ostringstream s;
  s << "section,name,quantity,binary,median,min,max,spread_pct,n\n";
  for (const KernelRow& r : rep.kernels) {
    const std::string name = r.algorithm + " " + r.params;
    csv_line(s, "kernel", name, "time_ms", "self", r.time);
    csv_line(s, "kernel", name, "time_1_thread_ms", "self", r.time_1_thread);
    csv_line(s, "kernel", name, "floor_ms", "self", measure({r.floor_ms}));
    csv_line(s, "kernel", name, "vs_floor", "self", measure({r.vs_floor()}));
    csv_line(s, "kernel", name, "time_u8_ms", "self", r.time_u8);
    csv_line(s, "kernel", name, "floor_u8_ms", "self", measure({r.floor_u8_ms}));
    csv_line(s, "kernel", name, "u8_vs_floor", "self", measure({r.u8_vs_floor()}));
    csv_line(s, "kernel", name, "render_ms", "self", r.cli_self);
    csv_line(s, "kernel", name, "render_ms", "base", r.cli_base);
  }
  csv_line(s, "estimate", "thesis defaults", "time_ms", "self", rep.estimate.time);
  csv_line(s, "estimate", "thesis defaults", "time_1_thread_ms", "self",
           rep.estimate.time_1_thread);
  csv_line(s, "estimate", "thesis defaults", "depth_ms", "self", rep.estimate.cli_self);
  csv_line(s, "estimate", "thesis defaults", "depth_ms", "base", rep.estimate.cli_base);
  for (const ProcessRow* p : {&rep.render_db, &rep.render_db_1_thread, &rep.info}) {
    csv_line(s, "process", p->name, "wall_ms", "self", p->wall_self);
    csv_line(s, "process", p->name, "wall_ms", "base", p->wall_base);
    csv_line(s, "process", p->name, "cpu_ms", "self", p->cpu_self);
    csv_line(s, "process", p->name, "cpu_ms", "base", p->cpu_base);
    csv_line(s, "process", p->name, "peak_mb", "self", p->rss_self);
    csv_line(s, "process", p->name, "peak_mb", "base", p->rss_base);
    for (const auto& [phase, m] : p->phases)
      csv_line(s, "process", p->name, phase + "_ms", "self", m);
  }
  for (const ViewerRow& v : rep.viewer) {
    csv_line(s, "viewer", v.tab + " " + v.change, "change_to_frame_ms", "self", v.self);
    csv_line(s, "viewer", v.tab + " " + v.change, "change_to_frame_ms", "base", v.base);
  }
  csv_line(s, "memory", "footprint", "peak_mb", "self", rep.footprint_self);
  csv_line(s, "memory", "footprint", "peak_mb", "base", rep.footprint_base);
  for (const MemoryRow& m : rep.memory) {
    csv_line(s, "memory", m.format, "peak_mb", "self", m.rss_self);
    csv_line(s, "memory", m.format, "peak_mb", "base", m.rss_base);
    csv_line(s, "memory", m.format, "input_plus_output_mb", "self",
             measure({m.input_mb + m.output_mb}));
  }
  return s.str();
}

}  // namespace lfapp::bench
