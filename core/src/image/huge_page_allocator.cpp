#include "lfview/image/huge_page_allocator.hpp"

#include <sys/mman.h>

#include <cstdint>
#include <cstdlib>

namespace lf::detail {
namespace {

std::size_t round_up(std::size_t bytes) {
  return (bytes + kHugePage - 1) / kHugePage * kHugePage;
}

}  // namespace

void* huge_page_allocate(std::size_t bytes) {
  if (bytes < kHugePageThreshold) {
    void* p = std::malloc(bytes ? bytes : 1);
    if (!p) throw std::bad_alloc();
    return p;
  }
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
  else
    munmap(p, round_up(bytes));
}

}  // namespace lf::detail
