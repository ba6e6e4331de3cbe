// Issue 13's speed point at thesis size (bench/real_cameras.hpp): one scene on
// rectangular, hexagonal and rotated grids of the same pixel count.
#include <cmath>
#include <cstdio>
#include <functional>
#include <vector>

#include "bench/grid_times.hpp"
#include "bench/real_cameras.hpp"
#include "lfview/render/algorithms.hpp"
#include "lfview/render/camera.hpp"
#include "lfview/synth/synth.hpp"

namespace lfapp::bench {

std::string run_grid_speed_at_thesis_size(int repeats, bool progress) {
  constexpr double kPitch = 74;
  constexpr int kRows = 72, kCols = 96, kPatch = 15;
  // A regular hexagonal array's rows are sqrt(3)/2 pitches apart: 83 of them
  // cover the height of 72 rectangular rows.
  const int hex_rows = int(std::lround(kRows * 2 / std::sqrt(3.0)));
  const char* names[3] = {"rectangular", "hexagonal", "rotated 1.5 deg"};
  struct Grid {
    lf::LightField lf;
    lf::DisparityMap k;
  };
  std::vector<Grid> grids;
  for (int kind = 0; kind < 3; ++kind) {
    lf::synth::Scene s =
        lf::synth::make_preset("portrait", {kPitch, kind == 1 ? hex_rows : kRows, kCols});
    if (kind == 1) {
      s.grid.layout = lf::GridLayout::Hexagonal;
      lf::regular_hex_pitch(lf::Stagger::Rows, kPitch, s.grid.pitch_x, s.grid.pitch_y);
    }
    if (kind == 2) s.grid.rotation = 1.5, s.grid.origin_x = s.grid.origin_y = 200;  // room to lean
    lf::LightField lf = lf::synth::generate(s).lf;
    lf::DisparityMap k = lf::estimate_disparity(lf, lf::DisparityParams{});
    grids.push_back({std::move(lf), std::move(k)});
    if (progress) std::fprintf(stderr, "bench grid speed: %s light field ready\n", names[kind]);
  }
  const std::function<void(const Grid&)> steps[5] = {
      [](const Grid& g) {
        lf::render_ssp(g.lf, lf::SspParams{{}, kPatch});
      },
      [](const Grid& g) {
        lf::render_sspb(g.lf, lf::SspbParams{{}, kPatch});
      },
      [](const Grid& g) { lf::estimate_disparity(g.lf, lf::DisparityParams{}); },
      [](const Grid& g) { lf::render_dm(g.lf, g.k, lf::DmParams{}); },
      [](const Grid& g) { lf::render_db(g.lf, g.k, lf::DbParams{}); }};
  const std::vector<std::vector<double>> t =
      grid_times(3, 5, repeats, [&](int kind, int step) { steps[step](grids[kind]); });

  char head[600];
  std::snprintf(head, sizeof head,
                "\n## Real cameras: rendering speed at thesis size\n\n"
                "portrait at %.0f px on %d x %d MIs (hexagonal: %d x %d, the same pixel count; "
                "rotated: 1.5 degrees), the fast paths: SSP and SSPB at patch %d, the thesis's "
                "estimate, DM and DB from it. Each time the median of %d runs after a warm-up, "
                "the three grids taking turns; the last rows divide by the rectangular grid's "
                "(issue 13: within 1.5x).\n\n"
                "| grid | SSP ms | SSPB ms | estimate ms | DM ms | DB ms |\n"
                "|---|---|---|---|---|---|\n",
                kPitch, kRows, kCols, hex_rows, kCols, kPatch, repeats);
  std::string md = head;
  for (int kind = 0; kind < 3; ++kind) {
    char line[200];
    std::snprintf(line, sizeof line, "| %s | %.2f | %.2f | %.2f | %.2f | %.2f |\n", names[kind],
                  t[kind][0], t[kind][1], t[kind][2], t[kind][3], t[kind][4]);
    md += line;
  }
  for (int kind = 1; kind < 3; ++kind) {
    char line[200];
    std::snprintf(line, sizeof line,
                  "| %s / rectangular | %.1fx | %.1fx | %.1fx | %.1fx | %.1fx |\n", names[kind],
                  t[kind][0] / t[0][0], t[kind][1] / t[0][1], t[kind][2] / t[0][2],
                  t[kind][3] / t[0][3], t[kind][4] / t[0][4]);
    md += line;
  }
  return md;
}

}  // namespace lfapp::bench
