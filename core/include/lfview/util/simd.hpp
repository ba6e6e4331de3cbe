#pragma once
// Which SIMD instruction set the fast kernels use. One binary runs on any
// x86-64: the kernels are compiled for several targets and the best one this
// CPU runs is chosen at run time (Highway dynamic dispatch).
#include <cstdint>
#include <string>
#include <vector>

namespace lf {

struct SimdTarget {
  int64_t id = 0;    // Highway's target bit
  std::string name;  // "AVX3" (AVX-512), "AVX2", "SSE4", "EMU128" (baseline SSE2)
};

// The targets compiled in that this CPU can run, best first.
std::vector<SimdTarget> simd_targets();
// Restricts dispatch to one target of simd_targets() (for tests and the
// bench); 0 restores the best.
void force_simd_target(int64_t id);
// The target the kernels dispatch to now.
SimdTarget simd_target_in_use();

}  // namespace lf
