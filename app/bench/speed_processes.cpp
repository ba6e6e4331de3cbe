// The speed group's process rows: this lfview and, with --baseline, another
// binary run the same command lines, alternately (this, baseline, this, ...),
// so that both see the same load. Times the commands report themselves
// ("rendered in", "estimated in", "change to frame") are read from their
// output; wall time, CPU time and peak memory come from wait4.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <functional>
#include <stdexcept>

#include "bench/process.hpp"
#include "bench/speed.hpp"
#include "lfview/util/csv.hpp"
#include "lfview/util/format.hpp"

namespace lfapp::bench {
namespace {

struct Binary {
  std::string label, path;  // label: "self" or "base"
};

// The number after the first `key` in `text`; NaN when absent.
double number_after(const std::string& text, const std::string& key) {
  const size_t at = text.find(key);
  if (at == std::string::npos) return NAN;
  char* end = nullptr;
  const double v = std::strtod(text.c_str() + at + key.size(), &end);
  return end == text.c_str() + at + key.size() ? NAN : v;
}

// Every number after `key`, in order.
std::vector<double> numbers_after(const std::string& text, const std::string& key) {
  std::vector<double> out;
  for (size_t at = text.find(key); at != std::string::npos; at = text.find(key, at + 1)) {
    const double v = number_after(text.substr(at), key);
    if (std::isfinite(v)) out.push_back(v);
  }
  return out;
}

class Runner {
 public:
  Runner(const SpeedOptions& o, SpeedReport& rep) : o_(o), rep_(rep) {
    bins_.push_back({"self", self_executable()});
    if (!o.baseline.empty()) bins_.push_back({"base", o.baseline});
  }
  bool has_baseline() const { return bins_.size() > 1; }

  // Runs args(binary) n times per binary, alternating; take(binary index,
  // result) for each run that exits 0, a note for each that does not.
  void run(int n, const std::function<std::vector<std::string>(const Binary&)>& args,
           const std::function<void(size_t, const ProcessResult&)>& take,
           const std::vector<std::string>& env = {}) {
    for (int k = 0; k < n; ++k)
      for (size_t b = 0; b < bins_.size(); ++b) {
        std::vector<std::string> argv = args(bins_[b]);
        argv.insert(argv.begin(), bins_[b].path);
        const ProcessResult r = run_process(argv, o_.work_dir + "/process", env);
        if (r.exit_code != 0) {
          std::string cmd;
          for (size_t i = 1; i < argv.size(); ++i) cmd += (i > 1 ? " " : "") + argv[i];
          note(bins_[b].label + " `" + cmd + "` exited " + std::to_string(r.exit_code) + ": " +
               r.err.substr(0, r.err.find('\n')));
          continue;
        }
        take(b, r);
      }
  }
  void note(const std::string& n) {
    if (std::find(rep_.notes.begin(), rep_.notes.end(), n) == rep_.notes.end())
      rep_.notes.push_back(n);
  }

 private:
  const SpeedOptions& o_;
  SpeedReport& rep_;
  std::vector<Binary> bins_;
};

// Per binary: the values taken, then their Measure.
struct Pair {
  std::vector<double> v[2];
  void add(size_t b, double x) {
    if (std::isfinite(x)) v[b].push_back(x);
  }
  Measure self() const { return measure(v[0]); }
  Measure base() const { return measure(v[1]); }
};

std::vector<std::string> kernel_args(const KernelRow& r) {
  const lf::RenderSettings& s = r.settings;
  std::vector<std::string> a = {"--algo", r.algorithm};
  if (s.algorithm == lf::Algorithm::SSP || s.algorithm == lf::Algorithm::SSPB)
    a.insert(a.end(), {"--ps", std::to_string(s.patch)});
  if (s.algorithm == lf::Algorithm::SSPB && s.window > 0)
    a.insert(a.end(), {"--ws", std::to_string(s.window)});
  if (s.algorithm == lf::Algorithm::SSPB || s.algorithm == lf::Algorithm::DB)
    a.insert(a.end(), {"--sigma", lf::fmt_num(s.sigma_x)});
  if (s.algorithm == lf::Algorithm::DB) a.insert(a.end(), {"--wsp", lf::fmt_num(s.wsp)});
  return a;
}

void progress(const SpeedOptions& o, const std::string& what, const Measure& self,
              const Measure& base, const char* unit) {
  if (!o.progress) return;
  std::fprintf(stderr, "bench: speed %-34s %9.1f %s", what.c_str(), self.t.median, unit);
  if (base.n) std::fprintf(stderr, "   baseline %9.1f %s", base.t.median, unit);
  std::fprintf(stderr, "\n");
}

}  // namespace

void run_speed_processes(const SpeedInputs& in, const SpeedOptions& o, SpeedReport& rep) {
  Runner run(o, rep);
  rep.baseline = o.baseline;
  const std::string png = in.path("png"), work = o.work_dir;
  // Decoding does not count in these times: BMP decodes fastest where written.
  const std::string kernel_input =
      std::find(in.formats.begin(), in.formats.end(), "bmp") != in.formats.end() ? in.path("bmp")
                                                                                 : png;

  for (KernelRow& r : rep.kernels) {
    Pair p;
    run.run(
        o.process_repeats,
        [&](const Binary&) {
          std::vector<std::string> a = {"render", kernel_input, "--mi", in.mi};
          const std::vector<std::string> k = kernel_args(r);
          a.insert(a.end(), k.begin(), k.end());
          if (r.settings.disparity) a.insert(a.end(), {"--kmap", in.kmap()});
          a.insert(a.end(), {"--png-level", "0", "-o", work + "/kernel.png"});
          return a;
        },
        [&](size_t b, const ProcessResult& res) {
          p.add(b, number_after(res.out, "rendered in "));
        });
    r.cli_self = p.self(), r.cli_base = p.base();
    progress(o, "render " + r.algorithm + " " + r.params, r.cli_self, r.cli_base, "ms");
  }

  {  // the estimator, as `lfview depth` reports it; the maps compared
    Pair p;
    run.run(
        o.process_repeats,
        [&](const Binary& b) {
          return std::vector<std::string>{
              "depth", png, "--mi", in.mi, "-q", "-o", work + "/depth-" + b.label + ".csv"};
        },
        [&](size_t b, const ProcessResult& res) {
          p.add(b, number_after(res.out, "estimated in "));
        });
    rep.estimate.cli_self = p.self(), rep.estimate.cli_base = p.base();
    if (run.has_baseline() && p.v[0].size() && p.v[1].size()) {
      rep.estimate.compared = true;
      rep.estimate.identical = lf::read_text_file(work + "/depth-self.csv") ==
                               lf::read_text_file(work + "/depth-base.csv");
    }
    progress(o, "depth (estimate)", rep.estimate.cli_self, rep.estimate.cli_base, "ms");
  }

  // Whole processes: wall and CPU time, peak memory; this binary's phases.
  auto whole = [&](ProcessRow& row, const std::string& name,
                   const std::function<std::vector<std::string>(const Binary&)>& args,
                   const std::vector<std::string>& env) {
    row.name = name;
    Pair wall, cpu, rss, compute;
    std::vector<std::pair<std::string, std::vector<double>>> phases;
    run.run(
        o.process_repeats, args,
        [&](size_t b, const ProcessResult& res) {
          wall.add(b, res.wall_ms), cpu.add(b, res.cpu_ms), rss.add(b, res.max_rss_mb);
          compute.add(b, number_after(res.out, "rendered in "));
          if (b != 0) return;
          for (const char* phase : {"decode", "estimate", "render", "quantise", "encode"}) {
            const double ms = number_after(res.out, std::string(" ") + phase + " ");
            if (!std::isfinite(ms)) continue;
            auto it = std::find_if(phases.begin(), phases.end(),
                                   [&](const auto& e) { return e.first == phase; });
            if (it == phases.end()) it = phases.insert(phases.end(), {phase, {}});
            it->second.push_back(ms);
          }
        },
        env);
    row.wall_self = wall.self(), row.wall_base = wall.base();
    row.cpu_self = cpu.self(), row.cpu_base = cpu.base();
    row.rss_self = rss.self(), row.rss_base = rss.base();
    row.compute_base = compute.base();
    for (const auto& [phase, v] : phases) row.phases.push_back({phase, measure(v)});
    progress(o, name + " (wall)", row.wall_self, row.wall_base, "ms");
  };
  auto render_db = [&](const Binary& b) {
    std::vector<std::string> a = {"render", png,  "--mi", in.mi,
                                  "--algo", "db", "-o",   work + "/db-" + b.label + ".png"};
    if (b.label == "self") a.push_back("--timings");
    return a;
  };
  whole(rep.render_db, "render --algo db", render_db, {});
  whole(rep.render_db_1_thread, "render --algo db (1 thread)", render_db, {"LFVIEW_THREADS=1"});
  whole(rep.info, "info --mi " + in.mi,
        [&](const Binary&) {
          return std::vector<std::string>{"info", png, "--mi", in.mi};
        },
        {});

  // The viewer: one shot per binary and tab, o.repeats changes back and forth.
  struct ViewerCase {
    const char* tab;
    std::string param, a, b;
  };
  const int ps = lf::synth::preset_patch(o.size.mi, 0.19);
  const std::vector<ViewerCase> viewer = {
      {"ssp", "ps", std::to_string(ps + 2), std::to_string(ps)},
      {"sspb", "ps", std::to_string(ps + 2), std::to_string(ps)},
      {"db", "wsp", "1.5", "2"}};  // DB from the map cached by the first rendering
  for (const ViewerCase& v : viewer) {
    ViewerRow row;
    row.tab = v.tab, row.change = v.param + " " + v.a + " <-> " + v.b;
    std::string script;
    for (int k = 0; k < o.repeats; ++k)
      script += (k ? "; " : "") + std::string("time-change ") + v.param + " " + (k % 2 ? v.b : v.a);
    Pair p;
    run.run(
        1,
        [&](const Binary& b) {
          return std::vector<std::string>{
              "shot", png,    "--mi", in.mi, "--tab",
              v.tab,  "--do", script, "-o",  work + "/shot-" + b.label + ".png"};
        },
        [&](size_t b, const ProcessResult& res) {
          for (double ms : numbers_after(res.out + res.err, "change to frame ")) p.add(b, ms);
        });
    row.self = p.self(), row.base = p.base();
    progress(o, std::string("viewer ") + v.tab + " " + row.change, row.self, row.base, "ms");
    rep.viewer.push_back(row);
  }

  {  // Each binary alone, for the memory rows' footprint
    Pair rss;
    run.run(
        1, [](const Binary&) { return std::vector<std::string>{"--version"}; },
        [&](size_t b, const ProcessResult& res) { rss.add(b, res.max_rss_mb); });
    rep.footprint_self = rss.self(), rep.footprint_base = rss.base();
    progress(o, "peak memory, --version", rep.footprint_self, rep.footprint_base, "MB");
  }

  // Peak memory per input format: SSP, whose own buffers are small.
  for (const std::string& f : in.formats) {
    MemoryRow row;
    row.format = f;
    row.input_mb = rep.input_mb;
    const int p = lf::synth::preset_patch(o.size.mi, 0.19);
    row.output_mb = double(o.size.cols) * p * o.size.rows * p * rep.channels / 1048576.0;
    Pair rss;
    run.run(
        1,
        [&](const Binary&) {
          return std::vector<std::string>{"render", in.path(f),
                                          "--mi",   in.mi,
                                          "--algo", "ssp",
                                          "--ps",   std::to_string(p),
                                          "-o",     work + "/memory.png"};
        },
        [&](size_t b, const ProcessResult& res) { rss.add(b, res.max_rss_mb); });
    row.rss_self = rss.self(), row.rss_base = rss.base();
    progress(o, "peak memory, " + f + " input", row.rss_self, row.rss_base, "MB");
    rep.memory.push_back(row);
  }
}

}  // namespace lfapp::bench
