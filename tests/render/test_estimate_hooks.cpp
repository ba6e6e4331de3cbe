// Progress and cancellation of disparity estimation (lf::EstimateHooks): they
// never change the map, and a cancelled estimate is not kept in the cache.
#include <doctest/doctest.h>

#include <atomic>

#include "lfview/render/disparity_cache.hpp"
#include "lfview/synth/demo.hpp"

TEST_CASE("estimation progress reaches 1 and leaves the map unchanged") {
  const lf::LightField lf = lf::make_demo_light_field({15, 4, 5});
  for (double alpha : {0.0, 0.0625}) {
    lf::DisparityParams p;
    p.alpha = alpha;
    std::atomic<int> calls{0};
    std::atomic<double> last{0};
    lf::EstimateHooks hooks;
    hooks.progress = [&](double v) {
      ++calls;
      double seen = last.load();
      while (v > seen && !last.compare_exchange_weak(seen, v)) {
      }
    };
    const lf::DisparityMap with = lf::estimate_disparity(lf, p, hooks);
    CHECK(with == lf::estimate_disparity(lf, p));
    CHECK(calls > 0);
    CHECK(last.load() == doctest::Approx(1.0));
  }
}

TEST_CASE("a cancelled estimate throws and the cache does not keep it") {
  const lf::LightField lf = lf::make_demo_light_field({15, 4, 5});
  lf::DisparityParams p;
  std::atomic<bool> cancel{true};
  lf::EstimateHooks hooks;
  hooks.cancel = &cancel;
  CHECK_THROWS_AS(lf::estimate_disparity(lf, p, hooks), lf::EstimationCancelled);
  lf::DisparityCache cache;
  CHECK_THROWS_AS(cache.get(lf, p, false, hooks), lf::EstimationCancelled);
  cancel = false;
  const auto map = cache.get(lf, p, false, hooks);
  CHECK(*map == lf::estimate_disparity(lf, p));
  CHECK(cache.estimations() == 2);  // the cancelled one did not count as a result
}
