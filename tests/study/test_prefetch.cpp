// Decoding ahead: requested pairs are decoded in the background, once.
#include <doctest/doctest.h>

#include <atomic>
#include <condition_variable>
#include <mutex>

#include "lfview/study/prefetch.hpp"
#include "lfview/study/session.hpp"
#include "lfview/util/error.hpp"
#include "support/vote_fixture.hpp"

TEST_CASE("prefetch: a requested pair is decoded in the background before it is taken") {
  std::atomic<int> decodes{0};
  std::mutex m;
  std::condition_variable cv;
  bool done = false;
  lf::PairPrefetcher p([&](size_t i) {
    ++decodes;
    lf::DecodedPair d;
    d.layout.height = int(i);
    {
      std::lock_guard lock(m);
      done = true;
    }
    cv.notify_all();
    return d;
  });
  p.request(4);
  p.request(4);  // once only
  CHECK(p.requested(4));
  {
    std::unique_lock lock(m);
    cv.wait(lock, [&] { return done; });  // it ran without anyone taking it
  }
  CHECK(decodes == 1);
  CHECK(p.take(4).layout.height == 4);
  CHECK_FALSE(p.requested(4));
  CHECK(p.take(7).layout.height == 7);  // never requested: decoded on the spot
  CHECK(decodes == 2);
}

TEST_CASE("prefetch: decode errors reach take(), decode_pair sizes both images for the screen") {
  lf::PairPrefetcher p([](size_t) -> lf::DecodedPair { throw lf::InputError("gone"); });
  p.request(0);
  CHECK_THROWS_WITH_AS(p.take(0), "gone", lf::InputError);

  const auto f = lftest::make_vote_fixture("prefetch-decode");
  const lf::Session s = lf::load_session(f.session_path);
  lf::Trial t;
  t.left = &s.image("img-a");   // 40x30
  t.right = &s.image("img-c");  // 60x30
  const lf::DecodedPair d = lf::decode_pair(t, {1920, 1080, 720, 220, 16});
  CHECK(d.layout.height == 480);  // 2:1 image in a 960 px half
  CHECK(d.left.width() == 640);
  CHECK(d.right.width() == 960);
  CHECK(d.left.height() == 480);
  CHECK(d.right.channels() == 4);
}
