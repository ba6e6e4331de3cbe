// The disparity estimator on synthetic scenes with known K (issue 4's
// accuracy tests; the estimator itself is tested in test_disparity.cpp).
#include <doctest/doctest.h>

#include "lfview/image/measures.hpp"
#include "lfview/render/disparity.hpp"
#include "lfview/synth/synth.hpp"

using namespace lf::synth;

TEST_CASE("synth estimator: one plane of patch size P, K = P on every textured MI") {
  for (int P : {7, 8, 11})
    for (double alpha : {0.0, lf::kDefaultAlpha}) {
      CAPTURE(P);
      CAPTURE(alpha);
      Scene s = make_preset("plane", {37, 8, 10});
      s.layers[0].patch = P;
      s.layers[0].texture.max_frequency = lf::band_limit_for_patch(P);
      const SynthResult r = generate(s);
      lf::DisparityParams p;
      p.alpha = alpha;
      const lf::DisparityMap k = lf::estimate_disparity(r.lf, p);
      const lf::PatchSizeAccuracy a = lf::patch_size_accuracy(k.k, r.truth.k, r.truth.textured);
      CHECK(a.textured == 80);
      CHECK(a.exact_textured == 1.0);
    }
}

TEST_CASE("synth estimator: two planes, alpha 0 recovers K on at least 95% of the textured MIs") {
  // A disc in front of a plane; the misses are MIs on the disc's rim, where
  // the neighbours see different layers, so the grid is large enough for the
  // rim to be under 5% of the MIs.
  const SynthResult r = generate(make_preset("two-planes", {37, 36, 48}));
  lf::DisparityParams p;
  p.alpha = 0;
  const lf::DisparityMap k = lf::estimate_disparity(r.lf, p);
  const lf::PatchSizeAccuracy a = lf::patch_size_accuracy(k.k, r.truth.k, r.truth.textured);
  CHECK(a.textured > 1700);
  CHECK(a.exact_textured >= 0.95);
  CHECK(a.mae_textured < 0.3);
}
