#include "lfview/image/huge_page_allocator.hpp"

#include <sys/mman.h>

#include <cstdint>
#include <cstdlib>
#include <mutex>
#include <vector>

namespace lf::detail {
namespace {

std::size_t round_up(std::size_t bytes) {
  return (bytes + kHugePage - 1) / kHugePage * kHugePage;
}

// Mappings freed lately, kept for the next buffer of the same size: a
// renderer's fresh output (the viewer's every change, repeated CLI-library
// calls) then costs no page faults, whose zeroing by the kernel took longer
// than the rendering itself (SSP at thesis size: 0.6 of 1.5 ms). Bounded:
// buffers up to 64 MiB, 128 MiB in all, and the oldest given back first.
constexpr std::size_t kRecycledMax = std::size_t(64) << 20, kRecycledTotal = std::size_t(128) << 20;

class Recycled {
 public:
  void* take(std::size_t size) {
    std::lock_guard lock(mutex_);
    for (size_t i = kept_.size(); i-- > 0;)
      if (kept_[i].size == size) {
        void* p = kept_[i].p;
        total_ -= size;
        kept_.erase(kept_.begin() + long(i));
        return p;
      }
    return nullptr;
  }
  // True when kept (the caller must not unmap it).
  bool keep(void* p, std::size_t size) {
    if (size > kRecycledMax) return false;
    std::vector<Entry> old;
    {
      std::lock_guard lock(mutex_);
      kept_.push_back({p, size});
      total_ += size;
      while (total_ > kRecycledTotal) {
        old.push_back(kept_.front());
        total_ -= kept_.front().size;
        kept_.erase(kept_.begin());
      }
    }
    for (const Entry& e : old) munmap(e.p, e.size);
    return true;
  }
  std::size_t total() {
    std::lock_guard lock(mutex_);
    return total_;
  }

 private:
  struct Entry {
    void* p;
    std::size_t size;
  };
  std::mutex mutex_;
  std::vector<Entry> kept_;
  std::size_t total_ = 0;
};

Recycled& recycled() {
  static Recycled* r = new Recycled;  // never destroyed: buffers may be freed during exit
  return *r;
}

}  // namespace

void* huge_page_allocate(std::size_t bytes) {
  if (bytes < kHugePageThreshold) {
    void* p = std::malloc(bytes ? bytes : 1);
    if (!p) throw std::bad_alloc();
    return p;
  }
  if (void* p = recycled().take(round_up(bytes))) return p;
  // Map one extra huge page, then unmap the unaligned head and tail so that
  // exactly [aligned, aligned + size) stays mapped.
  const std::size_t size = round_up(bytes), mapped = size + kHugePage;
  void* raw = mmap(nullptr, mapped, PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS, -1, 0);
  if (raw == MAP_FAILED) throw std::bad_alloc();
  const std::uintptr_t begin = reinterpret_cast<std::uintptr_t>(raw);
  const std::uintptr_t aligned = (begin + kHugePage - 1) / kHugePage * kHugePage;
  if (aligned > begin) munmap(raw, aligned - begin);
  const std::uintptr_t end = begin + mapped, aligned_end = aligned + size;
  if (end > aligned_end) munmap(reinterpret_cast<void*>(aligned_end), end - aligned_end);
  madvise(reinterpret_cast<void*>(aligned), size, MADV_HUGEPAGE);  // a hint: fine if refused
  return reinterpret_cast<void*>(aligned);
}

void huge_page_deallocate(void* p, std::size_t bytes) noexcept {
  if (!p) return;
  if (bytes < kHugePageThreshold)
    std::free(p);
  else if (!recycled().keep(p, round_up(bytes)))
    munmap(p, round_up(bytes));
}

void huge_page_release(void* p, std::size_t bytes) noexcept {
  if (!p) return;
  if (bytes < kHugePageThreshold)
    std::free(p);
  else
    munmap(p, round_up(bytes));
}

std::size_t huge_page_recycled_bytes() {
  return recycled().total();
}

}  // namespace lf::detail
