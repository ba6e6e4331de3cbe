#pragma once
// Disparity maps computed once and reused (spec section 8): rendering DM or DB
// again with another WSP, sigma or flip, from the CLI, the viewer or a batch,
// must not estimate again. Maps are keyed by everything the estimate depends
// on: the image content, the grid, the PoV, the block, alpha, the search
// limit, the implementation and, for the robust method, the flip.
#include <cstddef>
#include <cstdint>
#include <future>
#include <list>
#include <memory>
#include <mutex>

#include "lfview/render/disparity.hpp"

namespace lf {

// A 64-bit hash of an image's size, depth and every sample (parallel; about
// 10 ms for a 7104x5328 RGB image), so an edited or reloaded image never
// matches a stale map while an identical copy does. Remembered in the image
// (Image::remember_fingerprint) so rendering the same light field again does
// not hash it again; Image's non-const accessors forget it.
uint64_t image_fingerprint(const Image& image);

struct DisparityKey {
  uint64_t image = 0;
  GridSpec grid;
  int pov_row = 0, pov_col = 0;
  int block = 0;  // resolved
  double alpha = 0;
  int max_disparity = -1;
  bool reference = false;
  DisparityMethod method = DisparityMethod::Thesis;
  DisparitySearch search = DisparitySearch::Auto;  // robust only
  bool flip = false;  // robust only: it searches in the direction the flip gives
  bool skip = true;   // robust only: DisparityParams::skip_textureless
  bool operator==(const DisparityKey& o) const;
};

class DisparityCache {
 public:
  explicit DisparityCache(size_t capacity = 8) : capacity_(capacity) {}

  // The map for these parameters: cached, or estimated now (fast or
  // reference) and kept. Concurrent callers with one key share one estimate.
  // Throws InputError as estimate_disparity does. `hooks` (fast path only)
  // report progress and allow cancelling; a cancelled estimate is not kept.
  // A caller that finds the map being estimated by another waits for it.
  std::shared_ptr<const DisparityMap> get(const LightField& lf, const DisparityParams& params,
                                          bool reference = false, const EstimateHooks& hooks = {});

  // How many estimates actually ran (for tests and the viewer's status line).
  size_t estimations() const;
  void clear();

 private:
  using Future = std::shared_future<std::shared_ptr<const DisparityMap>>;
  struct Entry {
    DisparityKey key;
    Future map;
  };
  size_t capacity_;
  mutable std::mutex mutex_;
  std::list<Entry> entries_;  // most recently used first
  size_t estimations_ = 0;
};

// The process-wide cache that lf::render uses for DM and DB.
DisparityCache& shared_disparity_cache();

}  // namespace lf
