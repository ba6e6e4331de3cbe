#include "lfview/util/simd.hpp"

// The targets must be defined before any Highway header.
// clang-format off
#include "render/simd_targets.hpp"
#include <hwy/highway.h>
#include <hwy/targets.h>
// clang-format on

namespace lf {
namespace {
int64_t forced = 0;  // the mock set by force_simd_target (0: none)
}  // namespace

std::vector<SimdTarget> simd_targets() {
  std::vector<SimdTarget> out;
  hwy::SetSupportedTargetsForTest(0);  // list what the CPU runs, not the forced one
  for (int64_t t : hwy::SupportedAndGeneratedTargets()) out.push_back({t, hwy::TargetName(t)});
  hwy::SetSupportedTargetsForTest(forced);
  return out;
}

void force_simd_target(int64_t id) {
  forced = id;
  hwy::SetSupportedTargetsForTest(id);
}

SimdTarget simd_target_in_use() {
  const int64_t usable = hwy::SupportedTargets() & HWY_TARGETS;
  const int64_t best = usable & -usable;  // lower bits are better targets
  return {best, best ? hwy::TargetName(best) : "none"};
}

}  // namespace lf
