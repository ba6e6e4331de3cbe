#pragma once
// The renderers' one loop over output rows: TBB in chunks of 4 rows, and on
// this thread when the output is small (AV's one pixel per MI), where starting
// workers would cost more than the work.
#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <cstddef>

namespace lf::detail {

template <class Body>
void parallel_rows(int rows, Body&& body, size_t samples_per_row = size_t(1) << 16) {
  if (size_t(rows) * samples_per_row < (size_t(1) << 12)) {
    for (int y = 0; y < rows; ++y) body(y);
    return;
  }
  tbb::parallel_for(tbb::blocked_range<int>(0, rows, 4), [&](const tbb::blocked_range<int>& r) {
    for (int y = r.begin(); y != r.end(); ++y) body(y);
  });
}

}  // namespace lf::detail
