#include "lfview/study/prefetch.hpp"

#include <chrono>

#include "lfview/image/image_io.hpp"

namespace lf {

DecodedPair decode_pair(const Trial& trial, const ScreenGeometry& g) {
  const Image left = to_rgba8(load_image(trial.left->resolved_path));
  const Image right = to_rgba8(load_image(trial.right->resolved_path));
  DecodedPair d;
  d.layout = layout_pair(g.width, g.height, g.max_image_height, g.panel_height, g.margin,
                         left.width(), left.height(), right.width(), right.height(), g.gap);
  d.left = resize_rgba8(left, d.layout.left.width, d.layout.left.height);
  d.right = resize_rgba8(right, d.layout.right.width, d.layout.right.height);
  return d;
}

PairPrefetcher::~PairPrefetcher() {
  std::lock_guard lock(mutex_);
  for (auto& [index, job] : jobs_) job.wait();
}

void PairPrefetcher::request(size_t index) {
  std::lock_guard lock(mutex_);
  if (jobs_.count(index)) return;
  jobs_[index] = std::async(std::launch::async, decode_, index).share();
}

bool PairPrefetcher::requested(size_t index) const {
  std::lock_guard lock(mutex_);
  return jobs_.count(index) > 0;
}

bool PairPrefetcher::ready(size_t index) const {
  std::lock_guard lock(mutex_);
  auto it = jobs_.find(index);
  return it != jobs_.end() &&
         it->second.wait_for(std::chrono::seconds(0)) == std::future_status::ready;
}

DecodedPair PairPrefetcher::take(size_t index) {
  std::shared_future<DecodedPair> job;
  {
    std::lock_guard lock(mutex_);
    auto it = jobs_.find(index);
    if (it == jobs_.end()) return decode_(index);
    job = it->second;
    jobs_.erase(it);
  }
  return job.get();
}

}  // namespace lf
