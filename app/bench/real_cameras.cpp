// The real-camera accuracy rows (bench/real_cameras.hpp).
#include "bench/real_cameras.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>
#include <random>
#include <vector>

#include "bench/grid_times.hpp"
#include "lfview/image/image_io.hpp"
#include "lfview/image/measures.hpp"
#include "lfview/render/algorithms.hpp"
#include "lfview/render/find_grid.hpp"
#include "lfview/synth/synth.hpp"
#include "lfview/util/error.hpp"

namespace lfapp::bench {
namespace {

struct Tally {
  int n = 0, layout_right = 0, within = 0, failed = 0;
  std::vector<double> worst;
};

std::string row(const char* name, const Tally& t) {
  std::vector<double> w = t.worst;
  std::sort(w.begin(), w.end());
  char line[256];
  std::snprintf(line, sizeof line, "| %s | %d | %d | %d | %d | %.3f | %.3f |\n", name, t.n,
                t.layout_right, t.within, t.failed, w.empty() ? 0.0 : w[w.size() / 2],
                w.empty() ? 0.0 : w.back());
  return line;
}

// Each time is the median of kRepeats runs after a warm-up: the machine is
// shared and a single sub-millisecond run says little.
constexpr int kRepeats = 15;

// The share of textured MIs whose K is the ground truth's, in percent.
double k_right(const lf::DisparityMap& k, const lf::synth::GroundTruth& truth) {
  int textured = 0, right = 0;
  for (size_t m = 0; m < k.k.size(); ++m)
    if (truth.textured[m]) ++textured, right += k.k[m] == truth.k[m];
  return 100.0 * right / std::max(1, textured);
}

}  // namespace

std::string run_real_cameras(int count, unsigned seed, const std::string& real, bool progress) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(0, 1);
  // [kind][white]: kind 0 rectangular, 1 hexagonal rows, 2 hexagonal columns.
  Tally tally[3][2];
  for (int k = 0; k < count; ++k) {
    const int kind = k % 3;
    const double d = 15 + 65 * u(rng);
    lf::synth::Scene s =
        lf::synth::make_preset(k % 2 ? "portrait" : "two-planes",
                               {d, std::max(16, int(1100 / d)), std::max(20, int(1400 / d))});
    if (kind > 0) {
      s.grid.layout = lf::GridLayout::Hexagonal;
      s.grid.stagger = kind == 1 ? lf::Stagger::Rows : lf::Stagger::Columns;
      lf::regular_hex_pitch(s.grid.stagger, d, s.grid.pitch_x, s.grid.pitch_y);
    }
    s.grid.rotation = (u(rng) - 0.5) * 4;
    const double room = 0.04 * d * std::max(s.rows, s.cols) + 2;
    s.grid.origin_x = room + u(rng) * d;
    s.grid.origin_y = room + u(rng) * d;
    s.noise = 2;
    s.vignetting = 0.5;
    s.seed = k + 1;
    for (int m = 0; m < s.rows * s.cols / 20; ++m)
      s.dead.push_back({int(u(rng) * s.rows), int(u(rng) * s.cols)});
    const lf::synth::SynthResult r = lf::synth::generate(s);
    const lf::Image white = lf::synth::white_image(s);
    for (int w = 0; w < 2; ++w) {
      Tally& t = tally[kind][w];
      ++t.n;
      try {
        const lf::GridFinding f = lf::find_grid(r.lf.image, w ? &white : nullptr, "bench");
        const bool layout = f.camera.grid.layout == s.grid.layout &&
                            (kind == 0 || f.camera.grid.stagger == s.grid.stagger);
        t.layout_right += layout;
        const double worst = layout ? lf::synth::worst_centre_error(r.lf.grid, f.camera.grid) : 1e9;
        t.within += worst <= 0.3;
        t.worst.push_back(std::min(worst, 999.0));
      } catch (const lf::InputError&) {
        ++t.failed;
      }
    }
    if (progress)
      std::fprintf(stderr, "bench real cameras: %d of %d (pitch %.1f)\n", k + 1, count, d);
  }
  std::string md = "## Real cameras: calibrate on synthetic cameras\n\n";
  md += std::to_string(count) +
        " random cameras: pitch 15..80 px, rotation within +-2 degrees, random origin, noise "
        "2, vignetting 0.5, 5 % dead MIs. Worst MI centre error over the whole image against "
        "the truth (999: layout wrong).\n\n";
  md +=
      "| cameras | n | layout right | all MIs within 0.3 px | refused | median worst px | "
      "max worst px |\n|---|---|---|---|---|---|---|\n";
  const char* names[3][2] = {
      {"rectangular, lenslet image", "rectangular, white image"},
      {"hexagonal rows, lenslet image", "hexagonal rows, white image"},
      {"hexagonal columns, lenslet image", "hexagonal columns, white image"}};
  for (int kind = 0; kind < 3; ++kind)
    for (int w = 0; w < 2; ++w) md += row(names[kind][w], tally[kind][w]);

  // The real image, when the shared data is beside the checkout.
  if (!real.empty()) {
    const lf::GridFinding f = lf::find_grid(lf::load_image(real), nullptr, "real");
    char line[400];
    std::snprintf(line, sizeof line,
                  "\nReal image (plenopticjs-253a-crop.jpg; README: rectangular, flip, 74.56 x "
                  "74.47): %s, pitch %.3f x %.3f, rotation %.3f, flip %s (seam ratio %.2f "
                  "flipped, %.2f not), confidence %.2f.\n",
                  lf::layout_word(f.camera.grid.layout).c_str(), f.camera.grid.pitch_x,
                  f.camera.grid.pitch_y, f.camera.grid.rotation, f.camera.flip ? "on" : "off",
                  f.seam_flipped, f.seam_plain, f.confidence);
    md += line;
  } else {
    md += "\nReal image: not measured (give --real-image FILE).\n";
  }

  // The same scene on rectangular, hexagonal and rotated grids.
  md +=
      "\n## Real cameras: the same scene on three grids\n\n"
      "two-planes at 37 px, 30 x 40 MIs (hexagonal: 35 x 40, the same pixel count), noise 2. "
      "K right: the share of textured MIs whose K is the truth's, from the thesis's estimator "
      "(block default, alpha 0.0625, the default), the same with alpha 0, and the robust "
      "estimator (`--method robust`; on a hexagonal grid as docs/hexagonal-and-rotated-grids.md "
      "6.1 defines it). DB "
      "at its defaults from the thesis's estimate; times of the fast paths (SSP and SSPB at "
      "patch 7, DM and DB from the estimate), each the median of " +
      std::to_string(kRepeats) +
      " runs after a warm-up, the three grids taking turns (the rotated grid's stack is read "
      "when the file opens, not counted); the last rows divide each time by the rectangular "
      "grid's.\n\n"
      "| grid | K right, thesis | K right, thesis alpha 0 | K right, robust | DB PSNR dB | SSP ms "
      "| SSPB ms | estimate ms | DM ms | DB ms |\n"
      "|---|---|---|---|---|---|---|---|---|---|\n";
  const char* grid_names[3] = {"rectangular", "hexagonal", "rotated 1.5 deg"};
  struct Grid {
    lf::synth::Scene scene;
    lf::synth::SynthResult r;
    lf::DisparityMap k;
  };
  std::vector<Grid> grids;
  for (int kind = 0; kind < 3; ++kind) {
    lf::synth::Scene s = lf::synth::make_preset("two-planes", {37, kind == 1 ? 35 : 30, 40});
    s.noise = 2;
    if (kind == 1) {
      s.grid.layout = lf::GridLayout::Hexagonal;
      lf::regular_hex_pitch(lf::Stagger::Rows, 37, s.grid.pitch_x, s.grid.pitch_y);
    }
    if (kind == 2) s.grid.rotation = 1.5, s.grid.origin_x = 40;
    lf::synth::SynthResult r = lf::synth::generate(s);
    lf::DisparityMap k = lf::estimate_disparity(r.lf, lf::DisparityParams{});
    grids.push_back({s, std::move(r), std::move(k)});
  }
  const std::function<void(const Grid&)> steps[5] = {
      [](const Grid& g) {
        lf::render_ssp(g.r.lf, lf::SspParams{{}, 7});
      },
      [](const Grid& g) {
        lf::render_sspb(g.r.lf, lf::SspbParams{{}, 7});
      },
      [](const Grid& g) { lf::estimate_disparity(g.r.lf, lf::DisparityParams{}); },
      [](const Grid& g) { lf::render_dm(g.r.lf, g.k, lf::DmParams{}); },
      [](const Grid& g) { lf::render_db(g.r.lf, g.k, lf::DbParams{}); }};
  const std::vector<std::vector<double>> times =
      grid_times(3, 5, kRepeats, [&](int kind, int step) { steps[step](grids[kind]); });
  for (int kind = 0; kind < 3; ++kind) {
    const Grid& g = grids[kind];
    lf::DisparityParams plain;
    plain.alpha = 0;
    const double right_plain = k_right(lf::estimate_disparity(g.r.lf, plain), g.r.truth);
    lf::DisparityParams rp;
    rp.method = lf::DisparityMethod::Robust;
    char robust[32];
    std::snprintf(robust, sizeof robust, "%.1f %%",
                  k_right(lf::estimate_disparity(g.r.lf, rp), g.r.truth));
    const lf::ImageF db = lf::render_db(g.r.lf, g.k, lf::DbParams{});
    const lf::DbLayout L = lf::db_layout(g.r.lf.grid, g.k, lf::DbParams{});
    const lf::ImageF truth = lf::synth::render_all_in_focus(g.scene, L.M);
    const double psnr = lf::psnr(lf::interior(db, L.M), lf::interior(truth, L.M));
    const std::vector<double>& t = times[kind];
    char line[320];
    std::snprintf(line, sizeof line,
                  "| %s | %.1f %% | %.1f %% | %s | %.2f | %.2f | %.2f | %.2f | %.2f | %.2f |\n",
                  grid_names[kind], k_right(g.k, g.r.truth), right_plain, robust, psnr, t[0], t[1],
                  t[2], t[3], t[4]);
    md += line;
  }
  for (int kind = 1; kind < 3; ++kind) {
    char line[256];
    std::snprintf(
        line, sizeof line, "| %s / rectangular | | | | | %.1fx | %.1fx | %.1fx | %.1fx | %.1fx |\n",
        grid_names[kind], times[kind][0] / times[0][0], times[kind][1] / times[0][1],
        times[kind][2] / times[0][2], times[kind][3] / times[0][3], times[kind][4] / times[0][4]);
    md += line;
  }
  return md;
}

}  // namespace lfapp::bench
