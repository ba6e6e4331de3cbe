// Pixel buffers (lf::PixelVector): large ones are huge-page mappings, and a
// mapping freed is kept for the next buffer of the same size (no page faults
// for a renderer's fresh output); bounded, so memory is given back.
#include <doctest/doctest.h>

#include <cstdint>
#include <set>

#include "lfview/image/huge_page_allocator.hpp"

TEST_CASE(
    "huge page allocator: a freed mapping is reused for the same size, and the cache is bounded") {
  using lf::detail::huge_page_allocate;
  using lf::detail::huge_page_deallocate;
  const std::size_t size = std::size_t(6) << 20;
  void* a = huge_page_allocate(size);
  CHECK(reinterpret_cast<std::uintptr_t>(a) % lf::detail::kHugePage == 0);
  static_cast<unsigned char*>(a)[size - 1] = 7;  // writable to its end
  huge_page_deallocate(a, size);
  void* b = huge_page_allocate(size);
  CHECK(b == a);  // recycled
  void* c = huge_page_allocate(size);
  CHECK(c != b);  // only one was free
  huge_page_deallocate(b, size);
  huge_page_deallocate(c, size);
  // Far more than the cache holds: every buffer is usable, and freeing them
  // all keeps at most 128 MiB.
  std::set<void*> many;
  for (int k = 0; k < 40; ++k) many.insert(huge_page_allocate(size));
  CHECK(many.size() == 40);
  for (void* p : many) huge_page_deallocate(p, size);
  CHECK(lf::detail::huge_page_recycled_bytes() >= size);
  CHECK(lf::detail::huge_page_recycled_bytes() <= std::size_t(128) << 20);
  // Larger than 64 MiB: given back at once.
  const std::size_t before = lf::detail::huge_page_recycled_bytes();
  void* big = huge_page_allocate(std::size_t(80) << 20);
  huge_page_deallocate(big, std::size_t(80) << 20);
  CHECK(lf::detail::huge_page_recycled_bytes() == before);
  // Small buffers come from the heap.
  void* s = huge_page_allocate(1000);
  CHECK(s != nullptr);
  huge_page_deallocate(s, 1000);
}
