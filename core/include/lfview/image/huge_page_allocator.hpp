#pragma once
// An allocator for large pixel buffers that asks the kernel for transparent
// huge pages. On the virtual machines this project runs on, a first touch of
// a 4 KiB page costs ~20 us, so zero-filling a 52 MB render target took 290 ms
// with 4 KiB pages and 4 ms with 2 MiB pages (measured here). Buffers under
// 256 KiB use the ordinary heap. A mapping freed is kept (up to 64 MiB each,
// 128 MiB in all) for the next buffer of the same size, so a renderer's fresh
// output of a size seen before costs no faults at all.
#include <cstddef>
#include <new>
#include <utility>
#include <vector>

namespace lf {

namespace detail {
void* huge_page_allocate(std::size_t bytes);
void huge_page_deallocate(void* p, std::size_t bytes) noexcept;
// The same, never kept for reuse: for one-off buffers (a file's bytes).
void huge_page_release(void* p, std::size_t bytes) noexcept;
// The bytes of freed mappings kept for reuse (for tests).
std::size_t huge_page_recycled_bytes();
constexpr std::size_t kHugePage = std::size_t(1) << 21;  // 2 MiB
// Buffers from this size up get whole huge pages: one 2 MiB fault (~0.2 ms)
// beats the ~500 faults of 4 KiB (~10 ms) that glibc's own mmap would take.
constexpr std::size_t kHugePageThreshold = std::size_t(1) << 18;  // 256 KiB
}  // namespace detail

template <class T>
struct HugePageAllocator {
  using value_type = T;
  HugePageAllocator() = default;
  template <class U>
  HugePageAllocator(const HugePageAllocator<U>&) noexcept {}
  T* allocate(std::size_t n) {
    if (n > std::size_t(-1) / sizeof(T)) throw std::bad_alloc();
    return static_cast<T*>(detail::huge_page_allocate(n * sizeof(T)));
  }
  void deallocate(T* p, std::size_t n) noexcept { detail::huge_page_deallocate(p, n * sizeof(T)); }
  // resize(n) default-initialises (leaves samples as they are) instead of
  // zero-filling serially: renderers write every sample, in parallel.
  // assign(n, 0) and the (n, value) constructor still fill.
  template <class U>
  void construct(U* p) noexcept {
    ::new (static_cast<void*>(p)) U;
  }
  template <class U, class... Args>
  void construct(U* p, Args&&... args) {
    ::new (static_cast<void*>(p)) U(std::forward<Args>(args)...);
  }
  template <class U>
  bool operator==(const HugePageAllocator<U>&) const noexcept {
    return true;
  }
};

// A vector for pixel data.
template <class T>
using PixelVector = std::vector<T, HugePageAllocator<T>>;

}  // namespace lf
