// The disparity-map cache: estimate once per estimation parameters, reuse for
// every DM/DB rendering parameter.
#include <doctest/doctest.h>
#include <tbb/parallel_for.h>

#include "lfview/render/algorithms.hpp"
#include "lfview/render/disparity_cache.hpp"
#include "lfview/render/reference.hpp"
#include "lfview/util/error.hpp"
#include "support/scenes.hpp"

TEST_CASE("disparity cache: one estimate per key, shared by every caller") {
  lf::LightField lf = lftest::shifted_scene(4, 5, 13, 2);
  lf::DisparityCache cache;
  lf::DisparityParams p;
  p.block = 5;
  const auto a = cache.get(lf, p);
  const auto b = cache.get(lf, p);
  CHECK(a == b);
  CHECK(cache.estimations() == 1);
  CHECK(*a == lf::estimate_disparity(lf, p));
  lf::DisparityParams flipped = p;
  flipped.view.flip = true;  // flip does not change the estimate
  CHECK(cache.get(lf, flipped) == a);
  p.block = 0;  // the default for 13-pixel MIs is 3: a different key once resolved
  cache.get(lf, p);
  CHECK(cache.estimations() == 2);
  p.block = 5;
  p.alpha = 0.25;
  cache.get(lf, p);
  p.view.pov_col = 1;
  cache.get(lf, p);
  p.max_disparity = 1;
  cache.get(lf, p);
  CHECK(cache.estimations() == 5);
  CHECK(*cache.get(lf, p, true) == *cache.get(lf, p));  // reference: its own entry, the same map
  CHECK(cache.estimations() == 6);
  lf.image.data8()[100] ^= 1;  // other content: never a stale map
  cache.get(lf, p);
  CHECK(cache.estimations() == 7);
}

TEST_CASE("disparity cache: the robust method's map is keyed by the camera's flip and its skips") {
  // The robust method searches in the direction the flip gives
  // (docs/robust-estimator.md section 1); the thesis's ignores the flip.
  lf::LightField lf = lftest::shifted_scene(4, 5, 13, 2);
  lf::DisparityCache cache;
  lf::DisparityParams p;
  p.method = lf::DisparityMethod::Robust;
  p.block = 5;
  const auto a = cache.get(lf, p);
  lf.flip = true;
  const auto b = cache.get(lf, p);
  CHECK(cache.estimations() == 2);
  CHECK(*b == lf::estimate_disparity(lf, p));
  p.search = lf::DisparitySearch::Full;
  cache.get(lf, p);
  p.skip_textureless = false;
  cache.get(lf, p);
  CHECK(cache.estimations() == 4);
  lf::DisparityParams thesis;
  thesis.block = 5;
  const auto t = cache.get(lf, thesis);
  lf.flip = false;
  CHECK(cache.get(lf, thesis) == t);  // the thesis's map: one entry for both
  CHECK(cache.estimations() == 5);
  CHECK(a != b);
}

TEST_CASE("disparity cache: concurrent callers share one estimate") {
  const lf::LightField lf = lftest::random_scene(6, 6, 11, 3, 8, 2);
  lf::DisparityCache cache;
  lf::DisparityParams p;
  p.block = 5;
  tbb::parallel_for(0, 8, [&](int) { cache.get(lf, p); });
  CHECK(cache.estimations() == 1);
}

TEST_CASE("disparity cache: invalid parameters throw and cache nothing") {
  const lf::LightField lf = lftest::random_scene(3, 3, 9, 3, 8, 2);
  lf::DisparityCache cache;
  lf::DisparityParams p;
  p.block = 4;
  CHECK_THROWS_AS(cache.get(lf, p), lf::InputError);
  CHECK(cache.estimations() == 0);
}

TEST_CASE("lf::render DM/DB: re-rendering with other WSP, sigma or flip never re-estimates") {
  const lf::LightField lf = lftest::shifted_scene(4, 5, 13, 3);
  lf::RenderSettings s;
  s.algorithm = lf::Algorithm::DB;
  s.block = 5;
  s.alpha = 0.03125;
  const size_t before = lf::shared_disparity_cache().estimations();
  const lf::ImageF first = lf::render(lf, s);
  CHECK(lf::shared_disparity_cache().estimations() == before + 1);
  s.wsp = 1.5;
  s.sigma_x = s.sigma_y = 2;
  lf::render(lf, s);
  lf::LightField flipped = lf;  // the camera's flip: the same image, the same map
  flipped.flip = true;
  lf::render(flipped, s);
  s.algorithm = lf::Algorithm::DM;
  const lf::ImageF dm = lf::render(lf, s);
  CHECK(lf::shared_disparity_cache().estimations() == before + 1);
  CHECK(dm.width == 5 * 3);  // K = 3 everywhere
  // A given map is used as it is, without estimating.
  s.disparity = std::make_shared<const lf::DisparityMap>(4, 5, 2);
  CHECK(lf::render(lf, s).width == 5 * 2);
  CHECK(lf::shared_disparity_cache().estimations() == before + 1);
  // The reference path agrees with the fast one through lf::render.
  s.disparity.reset();
  s.algorithm = lf::Algorithm::DB;
  CHECK(lf::max_abs_difference(lf::render(lf, s),
                               lf::render(lf, s, lf::Implementation::Reference)) <= 0.5 / 255);
}

TEST_CASE("image fingerprint: remembered once computed, forgotten by an edit, carried by a copy") {
  lf::LightField lf = lftest::shifted_scene(4, 5, 13, 2);
  CHECK(lf.image.remembered_fingerprint() == 0);
  const uint64_t h = lf::image_fingerprint(lf.image);
  CHECK(h != 0);
  CHECK(lf.image.remembered_fingerprint() == h);  // the next render does not hash again
  const lf::Image copy = lf.image;
  CHECK(copy.remembered_fingerprint() == h);
  lf.image.set(0, 0, 0, 1.0 - lf.image.get(0, 0, 0));  // an edit
  CHECK(lf.image.remembered_fingerprint() == 0);
  CHECK(lf::image_fingerprint(lf.image) != h);
  lf::Image edited = copy;
  edited.data8()[1] ^= 1;  // through the non-const accessor
  CHECK(lf::image_fingerprint(edited) != h);
}
