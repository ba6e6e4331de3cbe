#pragma once
// Runs a test body once per SIMD target this CPU can run (each forced in
// turn, the target named in failures), then restores the best target.
#include <doctest/doctest.h>

#include "lfview/util/simd.hpp"

namespace lftest {

template <class F>
void for_each_simd_target(F&& body) {
  struct Restore {
    ~Restore() { lf::force_simd_target(0); }
  } restore;
  const auto targets = lf::simd_targets();
  REQUIRE(!targets.empty());
  for (const lf::SimdTarget& t : targets) {
    lf::force_simd_target(t.id);
    REQUIRE(lf::simd_target_in_use().id == t.id);
    INFO("SIMD target " << t.name);
    body();
  }
}

}  // namespace lftest
