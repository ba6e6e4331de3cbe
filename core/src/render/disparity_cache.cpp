// The disparity-map cache and the image fingerprint it is keyed by.
#include "lfview/render/disparity_cache.hpp"

#include <tbb/parallel_for.h>

#include <cstring>
#include <vector>

#include "lfview/render/reference.hpp"

namespace lf {
namespace {

uint64_t mix(uint64_t x) {  // splitmix64 finaliser
  x += 0x9e3779b97f4a7c15ull;
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ull;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebull;
  return x ^ (x >> 31);
}

uint64_t hash_bytes(const unsigned char* p, size_t n, uint64_t seed) {
  uint64_t h = mix(seed ^ n);
  size_t k = 0;
  for (; k + 8 <= n; k += 8) {
    uint64_t w;
    std::memcpy(&w, p + k, 8);
    h = (h ^ mix(w)) * 0x9fb21c651e98df25ull;
  }
  uint64_t tail = 0;
  std::memcpy(&tail, p + k, n - k);
  return mix(h ^ tail);
}

}  // namespace

uint64_t image_fingerprint(const Image& image) {
  if (const uint64_t known = image.remembered_fingerprint()) return known;
  const unsigned char* bytes =
      image.bits() == 16 ? reinterpret_cast<const unsigned char*>(image.data16()) : image.data8();
  const size_t n = image.byte_size(), chunk = size_t(1) << 20;
  const size_t chunks = (n + chunk - 1) / chunk;
  std::vector<uint64_t> part(chunks);
  tbb::parallel_for(size_t(0), chunks, [&](size_t c) {
    part[c] = hash_bytes(bytes + c * chunk, std::min(chunk, n - c * chunk), c);
  });
  uint64_t h = mix((uint64_t(image.width()) << 32) ^ (uint64_t(image.height()) << 8) ^
                   (uint64_t(image.channels()) << 5) ^ uint64_t(image.bits()));
  for (uint64_t p : part) h = mix(h ^ p);
  h += h == 0;  // 0 means "not remembered"
  image.remember_fingerprint(h);
  return h;
}

bool DisparityKey::operator==(const DisparityKey& o) const {
  return image == o.image && grid == o.grid && pov_row == o.pov_row && pov_col == o.pov_col &&
         block == o.block && alpha == o.alpha && max_disparity == o.max_disparity &&
         reference == o.reference && method == o.method && search == o.search && flip == o.flip &&
         skip == o.skip;
}

std::shared_ptr<const DisparityMap> DisparityCache::get(const LightField& lf,
                                                        const DisparityParams& params,
                                                        bool reference,
                                                        const EstimateHooks& hooks) {
  const DisparityParams p = resolve(lf.grid, params);  // invalid input throws before any caching
  const bool robust = p.method == DisparityMethod::Robust;  // the thesis's is flip-invariant
  // The samples the estimator reads: a hexagonal or rotated grid's stack (which
  // devignetting may have divided, docs/devignetting.md), else the image.
  DisparityKey key{image_fingerprint(lf.stack ? lf.stack->image : lf.image),
                   lf.grid.spec(),
                   p.view.pov_row,
                   p.view.pov_col,
                   p.block,
                   p.alpha,
                   p.max_disparity,
                   reference,
                   p.method,
                   robust ? p.search : DisparitySearch::Auto,
                   robust && lf.flip,
                   !robust || p.skip_textureless};
  std::promise<std::shared_ptr<const DisparityMap>> promise;
  Future found;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    for (auto it = entries_.begin(); it != entries_.end(); ++it)
      if (it->key == key) {
        entries_.splice(entries_.begin(), entries_, it);  // most recently used first
        found = it->map;
        break;
      }
    if (!found.valid()) {
      entries_.push_front({key, promise.get_future().share()});
      if (entries_.size() > capacity_) entries_.pop_back();
      ++estimations_;
    }
  }
  if (found.valid())
    return found.get();  // waits, outside the lock, if another caller is estimating
  try {
    auto map = std::make_shared<const DisparityMap>(reference ? reference::estimate_disparity(lf, p)
                                                              : estimate_disparity(lf, p, hooks));
    promise.set_value(map);
    return map;
  } catch (...) {
    promise.set_exception(std::current_exception());
    std::lock_guard<std::mutex> lock(mutex_);
    entries_.remove_if([&](const Entry& e) { return e.key == key; });
    throw;
  }
}

size_t DisparityCache::estimations() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return estimations_;
}

void DisparityCache::clear() {
  std::lock_guard<std::mutex> lock(mutex_);
  entries_.clear();
}

DisparityCache& shared_disparity_cache() {
  static DisparityCache cache;
  return cache;
}

}  // namespace lf
