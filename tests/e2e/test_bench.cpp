// `lfview bench` on a tiny configuration: every output written, every CSV
// column filled (timings are not asserted: they are the bench's business).
#include <doctest/doctest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

#include "bench/bench.hpp"
#include "bench/probe.hpp"
#include "bench/traffic.hpp"
#include "support/run_command.hpp"

namespace {

std::vector<std::vector<std::string>> read_csv(const std::string& path) {
  std::ifstream in(path);
  std::vector<std::vector<std::string>> rows;
  std::string line;
  while (std::getline(in, line)) {
    std::vector<std::string> fields;
    std::stringstream ss(line);
    std::string f;
    while (std::getline(ss, f, ',')) fields.push_back(f);
    if (!line.empty() && line.back() == ',') fields.push_back("");
    rows.push_back(fields);
  }
  return rows;
}

}  // namespace

TEST_CASE("bench: a tiny run fills every CSV column and writes the table and chart") {
  const std::string dir = lftest::scratch_dir("bench-tiny");
  auto r = lftest::run_lfview({"bench", "--preset", "plane", "--preset", "two-planes", "--mi", "15",
                               "--grid", "4x5", "--repeats", "1", "--ref-crop", "2,2", "-q",
                               "--design-seeds", "0", "-o", dir});
  REQUIRE(r.exit_code == 0);
  CHECK(r.err.empty());                                              // -q
  CHECK_FALSE(std::filesystem::exists(dir + "/bench-designs.csv"));  // --design-seeds 0
  const auto rows = read_csv(dir + "/bench.csv");
  REQUIRE(rows.size() > 5);
  const size_t columns = rows[0].size();
  CHECK(columns >= 20);
  std::set<std::string> algorithms;
  for (size_t i = 1; i < rows.size(); ++i) {
    CAPTURE(i);
    REQUIRE(rows[i].size() == columns);
    for (size_t c = 0; c < columns; ++c) {
      CAPTURE(rows[0][c]);
      CHECK_FALSE(rows[i][c].empty());
      CHECK(rows[i][c] != "nan");
    }
    algorithms.insert(rows[i][2]);
  }
  CHECK(algorithms.count("av"));
  CHECK(algorithms.count("ssp"));
  CHECK(algorithms.count("sspb"));
  CHECK(algorithms.count("dm"));
  CHECK(algorithms.count("db"));
  CHECK(std::filesystem::file_size(dir + "/bench-15px-4x5.png") > 1000);
  const auto est = read_csv(dir + "/bench-estimator.csv");
  // Two scenes: three alphas, the robust method and its two variants with a skip off.
  REQUIRE(est.size() == 1 + 2 * 6);
  CHECK(est[4][2] == "robust");
  CHECK(est[5][2] == "robust search=full");
  CHECK(est[6][2] == "robust skip=off");
  for (size_t i = 1; i < est.size(); ++i) {
    REQUIRE(est[i].size() == est[0].size());
    for (size_t c = 0; c < est[0].size(); ++c) {
      CAPTURE(est[0][c]);
      CHECK_FALSE(est[i][c].empty());
      CHECK(est[i][c] != "nan");
    }
  }
  CHECK(r.out.find("| algorithm | params |") != std::string::npos);
  CHECK(r.out.find("Pareto") != std::string::npos);
  // The targets table: one row per scene, the thesis estimator's K exact and
  // DB from its map beside the robust one's, every cell filled.
  const size_t targets = r.out.find("## Robust estimator against issue 15's targets");
  REQUIRE(targets != std::string::npos);
  CHECK(r.out.find("| thesis alpha=0 / 0.0625 |", targets) != std::string::npos);
  for (const char* scene : {"\n| plane | ", "\n| two-planes | "}) {
    const size_t row = r.out.find(scene, targets);
    REQUIRE_MESSAGE(row != std::string::npos, scene);
    const std::string line = r.out.substr(row + 1, r.out.find('\n', row + 1) - row - 1);
    INFO(line);
    CHECK(std::count(line.begin(), line.end(), '|') == 10);
    CHECK(line.find("| - ") == std::string::npos);
    CHECK(line.find("% / ") != std::string::npos);  // thesis alpha=0 / 0.0625
  }
}

TEST_CASE(
    "bench: --quick has the design rows (adaptive / random and adaptive / full JOD RMSE) at 8 "
    "seeds") {
  const std::string dir = lftest::scratch_dir("bench-designs");
  auto r = lftest::run_lfview({"bench", "--quick", "--preset", "plane", "--algo", "av", "--mi",
                               "15", "--grid", "4x5", "--repeats", "1", "--ref-crop", "2,2",
                               "--quiet", "--no-chart", "--out", dir});
  INFO(r.out << r.err);
  REQUIRE(r.exit_code == 0);
  const auto rows = read_csv(dir + "/bench-designs.csv");
  REQUIRE(rows.size() == 1 + 2 * 3);  // 56 and 112 trials, three designs each
  REQUIRE(rows[0].size() == 9);
  CHECK(rows[0][3] == "design");
  CHECK(rows[0][7] == "adaptive_ratio");
  std::set<std::string> trials, designs;
  for (size_t i = 1; i < rows.size(); ++i) {
    CAPTURE(i);
    REQUIRE(rows[i].size() == rows[0].size());
    CHECK(rows[i][1] == "8");  // --quick: 8 seeds (the full run 16)
    trials.insert(rows[i][0]);
    designs.insert(rows[i][3]);
    const double mean = std::stod(rows[i][4]), ratio = std::stod(rows[i][7]);
    CHECK(mean > 0);
    CHECK(std::stod(rows[i][5]) <= mean);
    CHECK(std::stod(rows[i][6]) >= mean);
    if (rows[i][3] == "adaptive") CHECK(ratio == doctest::Approx(1.0));
  }
  CHECK(trials == std::set<std::string>{"56", "112"});
  CHECK(designs == std::set<std::string>{"adaptive", "random", "full"});
  // The Markdown says by how much, with the table's own ratio columns.
  for (const char* text : {"## Subjective test designs", "| adaptive / random | adaptive / full |",
                           "below the random design's", "below the full design's"})
    CHECK_MESSAGE(r.out.find(text) != std::string::npos, text);
}

TEST_CASE("bench: --stress on a tiny scene finds no NaN or Inf") {
  const std::string dir = lftest::scratch_dir("bench-stress");
  auto r = lftest::run_lfview(
      {"bench", "--stress", "--mi", "11", "--grid", "4x5", "--ref-crop", "2,2", "--out", dir});
  // --out is kept beside -o; the option names match analyze's.
  CHECK(r.exit_code == 0);
  CHECK(r.out.find("**NaN: 0, Inf: 0**") != std::string::npos);
  CHECK(std::filesystem::exists(dir + "/stress.csv"));
}

TEST_CASE("bench: --no-charts writes the tables without charts, like analyze's option") {
  const std::string dir = lftest::scratch_dir("bench-no-charts");
  const auto r = lftest::run_lfview({"bench", "--preset", "plane", "--mi", "15", "--grid", "4x5",
                                     "--repeats", "1", "--ref-crop", "2,2", "-q", "--no-charts",
                                     "--design-seeds", "0", "-o", dir});
  REQUIRE(r.exit_code == 0);
  CHECK(std::filesystem::exists(dir + "/bench.csv"));
  CHECK_FALSE(std::filesystem::exists(dir + "/bench-15px-4x5.png"));
}

TEST_CASE("bench: bad options exit 2") {
  CHECK(lftest::run_lfview({"bench", "--quick", "--stress"}).exit_code == 2);
  CHECK(lftest::run_lfview({"bench", "--algo", "fast"}).exit_code == 2);
  CHECK(lftest::run_lfview({"bench", "--grid", "3"}).exit_code == 2);
  CHECK(lftest::run_lfview({"bench", "--scene", "/nonexistent.json"}).exit_code == 2);
}

TEST_CASE("bench: the Pareto front, the memory floor and the traffic model") {
  using namespace lfapp::bench;
  auto run = [](const char* algorithm, double ms, double psnr) {
    Run r;
    r.algorithm.assign(algorithm);
    r.time_median_ms = ms;
    r.psnr_common = psnr;
    return r;
  };
  const std::vector<Run> runs = {run("a", 1, 20), run("b", 2, 30),
                                 run("c", 3, 25)};  // c: slower and worse than b
  const auto rows = summarize_runs(runs);
  REQUIRE(rows.size() == 3);
  CHECK(rows[0].pareto);
  CHECK(rows[1].pareto);
  CHECK_FALSE(rows[2].pareto);
  CHECK(memory_floor_ms(1 << 20, 1 << 21) > 0);
  CHECK(memory_floor_ms(1 << 21, 1 << 10) > 0);
  const auto scene = lf::synth::make_preset("plane", {15, 2, 3});
  const auto synth = lf::synth::generate(scene);
  lf::RenderSettings s;
  s.algorithm = lf::Algorithm::SSP;
  s.patch = 5;
  const Traffic t = traffic(synth.lf, s, nullptr, lf::render(synth.lf, s));
  CHECK(t.read_bytes == 6u * 25 * 3);
  CHECK(t.write_bytes == 6u * 25 * 3 * 4);
  const lf::LightField crop = crop_light_field(synth.lf, 1, 2);
  CHECK(crop.grid.rows() == 1);
  CHECK(crop.grid.cols() == 2);
  CHECK(crop.image.get(16, 3, 1) == synth.lf.image.get(16, 3, 1));
}

TEST_CASE("bench: --speed on a tiny scene, beside a baseline binary, fills every row") {
  const std::string dir = lftest::scratch_dir("bench-speed");
  // The baseline is this binary too: the rows must then hold both columns.
  auto r = lftest::run_lfview({"bench", "--speed", "--mi", "11", "--grid", "4x5", "--repeats", "1",
                               "--baseline", LFVIEW_BINARY, "--quiet", "--out", dir});
  INFO(r.out << r.err);
  REQUIRE(r.exit_code == 0);
  const auto rows = read_csv(dir + "/bench-speed.csv");
  REQUIRE(rows.size() > 10);
  REQUIRE(rows[0].size() == 9);
  std::set<std::string> sections, self, base;
  for (size_t i = 1; i < rows.size(); ++i) {
    CAPTURE(i);
    REQUIRE(rows[i].size() == rows[0].size());
    sections.insert(rows[i][0]);
    (rows[i][3] == "self" ? self : base).insert(rows[i][0] + " " + rows[i][1] + " " + rows[i][2]);
    CHECK(rows[i][4] != "nan");
  }
  CHECK(sections == std::set<std::string>{"kernel", "estimate", "process", "viewer", "memory"});
  for (const char* q : {"kernel ssp ps=3 render_ms", "estimate thesis defaults depth_ms",
                        "process render --algo db wall_ms", "process info --mi 11 peak_mb",
                        "viewer ssp ps 5 <-> 3 change_to_frame_ms", "memory footprint peak_mb",
                        "memory png peak_mb", "memory bmp peak_mb"}) {
    CHECK_MESSAGE(self.count(q), q);
    CHECK_MESSAGE(base.count(q), q);
  }
  CHECK(self.count("process render --algo db decode_ms"));  // render --timings, this binary's
  for (const char* text : {"## Speed: where the user waits", "| | baseline | this build | target |",
                           "SSP (PS", "viewer sspb", "map identical", "peak memory beyond"})
    CHECK_MESSAGE(r.out.find(text) != std::string::npos, text);
}

TEST_CASE("render --timings prints the phases, wall and CPU") {
  const std::string dir = lftest::scratch_dir("render-timings");
  auto r =
      lftest::run_lfview({"render", "demo", "--algo", "dm", "--timings", "-o", dir + "/a.png"});
  REQUIRE(r.exit_code == 0);
  for (const char* phase : {"decode ", "estimate ", "render ", "quantise ", "encode "})
    CHECK_MESSAGE(r.out.find(phase) != std::string::npos, phase);
  CHECK(r.out.find("timings (wall ms / CPU ms):") != std::string::npos);
}
