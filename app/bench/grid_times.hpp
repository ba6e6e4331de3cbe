#pragma once
// Render times of one scene on several grids (bench --real-cameras): every
// repetition runs the grids in turn, so that the shared machine's changing
// load falls on all of them alike; each time is the median after a warm-up.
#include <functional>
#include <vector>

namespace lfapp::bench {

// times[grid][step]: the median of `repeats` runs of run(grid, step), in ms.
std::vector<std::vector<double>> grid_times(int grids, int steps, int repeats,
                                            const std::function<void(int grid, int step)>& run);

}  // namespace lfapp::bench
