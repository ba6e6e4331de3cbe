// Render times of one scene on several grids (bench/grid_times.hpp).
#include "bench/grid_times.hpp"

#include <algorithm>
#include <chrono>

namespace lfapp::bench {

std::vector<std::vector<double>> grid_times(int grids, int steps, int repeats,
                                            const std::function<void(int grid, int step)>& run) {
  std::vector<std::vector<double>> times(static_cast<size_t>(grids),
                                         std::vector<double>(static_cast<size_t>(steps)));
  for (int step = 0; step < steps; ++step) {
    std::vector<std::vector<double>> t(static_cast<size_t>(grids));
    for (int rep = 0; rep <= repeats; ++rep)
      for (int g = 0; g < grids; ++g) {
        const auto t0 = std::chrono::steady_clock::now();
        run(g, step);
        const double ms =
            std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0)
                .count();
        if (rep > 0) t[g].push_back(ms);  // the first is the warm-up
      }
    for (int g = 0; g < grids; ++g) {
      std::sort(t[g].begin(), t[g].end());
      times[g][step] = t[g][t[g].size() / 2];
    }
  }
  return times;
}

}  // namespace lfapp::bench
