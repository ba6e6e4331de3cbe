// The viewer's background worker: the newest request of a slot wins, a
// running one is cancelled (through its TBB context and its flag).
#include <doctest/doctest.h>
#include <tbb/parallel_for.h>

#include <atomic>
#include <chrono>
#include <thread>
#include <vector>

#include "viewer/render_worker.hpp"

TEST_CASE("RenderWorker: a newer task replaces the pending one of its slot") {
  std::atomic<bool> release{false};
  std::vector<int> ran;
  std::mutex m;
  lfapp::RenderWorker worker;
  // Slot 1 is busy until released, so slot 2's tasks queue up behind it.
  worker.submit(1, [&](const lfapp::CancelToken&) {
    while (!release) std::this_thread::sleep_for(std::chrono::milliseconds(1));
  });
  for (int i = 0; i < 5; ++i)
    worker.submit(2, [&, i](const lfapp::CancelToken&) {
      std::lock_guard lock(m);
      ran.push_back(i);
    });
  CHECK_FALSE(worker.idle());
  release = true;
  worker.wait_idle();
  REQUIRE(ran.size() == 1);
  CHECK(ran[0] == 4);
  CHECK(worker.idle());
}

TEST_CASE("RenderWorker: a newer task cancels the running one of its slot") {
  std::atomic<bool> started{false}, saw_cancel{false};
  std::atomic<long> iterations{0};
  lfapp::RenderWorker worker;
  worker.submit(3, [&](const lfapp::CancelToken& token) {
    started = true;
    // A long parallel loop, as lf::render runs: cancellation stops it early.
    tbb::parallel_for(0, 1 << 20, [&](int) {
      ++iterations;
      std::this_thread::sleep_for(std::chrono::microseconds(50));
    });
    saw_cancel = token.cancelled();
  });
  // The event: the loop is running (it would take about a minute to finish).
  while (!started || iterations == 0) std::this_thread::sleep_for(std::chrono::milliseconds(1));
  std::atomic<bool> second{false};
  worker.submit(3, [&](const lfapp::CancelToken& token) { second = !token.cancelled(); });
  worker.wait_idle();
  CHECK(saw_cancel);
  CHECK(iterations < (1 << 20));
  CHECK(second);
}

TEST_CASE(
    "RenderWorker: an exception a task did not catch is reported with its slot, and the worker "
    "goes on") {
  std::mutex m;
  std::vector<std::pair<int, std::string>> errors;
  lfapp::RenderWorker worker(nullptr, [&](int slot, const std::string& what) {
    std::lock_guard lock(m);
    errors.push_back({slot, what});
  });
  worker.submit(4, [](const lfapp::CancelToken&) { throw std::runtime_error("boom"); });
  worker.wait_idle();
  std::atomic<bool> ran{false};
  worker.submit(5, [&](const lfapp::CancelToken&) { ran = true; });
  worker.wait_idle();
  REQUIRE(errors.size() == 1);
  CHECK(errors[0].first == 4);
  CHECK(errors[0].second == "boom");
  CHECK(ran);
}
