#include "heap_pages.hpp"

#include <cstdint>
#include <cstdlib>  // defines __GLIBC__ on glibc

#if defined(__has_feature)
#if __has_feature(address_sanitizer)
#define SEPDYN_SANITIZED_HEAP  // the sanitizer's allocator owns the heap
#endif
#elif defined(__SANITIZE_ADDRESS__)
#define SEPDYN_SANITIZED_HEAP
#endif

#if defined(__linux__) && defined(__GLIBC__) && !defined(SEPDYN_SANITIZED_HEAP)
#define SEPDYN_HUGE_HEAP_PAGES
#include <malloc.h>
#include <unistd.h>

#include <sys/mman.h>
#endif

namespace cli {

void prefer_huge_heap_pages([[maybe_unused]] bool one_heap) {
#ifdef SEPDYN_HUGE_HEAP_PAGES
  constexpr std::uintptr_t kHugePage = std::uintptr_t{2} << 20;
  constexpr std::uintptr_t kSmallPage = 4096;
  constexpr int kHeapReserve = 8 << 20;  // the brk heap grows by this much at a time
  // the heap grown and never given back, and large blocks taken from it rather than mapped one
  // by one: so every block lands in the pages advised below
  if (one_heap) mallopt(M_ARENA_MAX, 1);
  mallopt(M_MMAP_THRESHOLD, 32 << 20);  // glibc's largest
  mallopt(M_TRIM_THRESHOLD, 256 << 20);
  mallopt(M_TOP_PAD, kHeapReserve);
  // The next blocks would follow a small probe block. A block never freed nor touched fills
  // the space from there to near the next 2 MB boundary, and grows the heap by the reserve. Its
  // header and the free space's stay below the boundary: a page touched above it before the
  // advice would keep that 2 MB in small pages.
  static void* volatile probe = std::malloc(64);
  const auto at = reinterpret_cast<std::uintptr_t>(probe) + 64;
  const std::uintptr_t first = (at + 4 * kSmallPage + kHugePage - 1) & ~(kHugePage - 1);
  static void* volatile gap = std::malloc(first - at - 2 * kSmallPage);
  const auto end = reinterpret_cast<std::uintptr_t>(sbrk(0));
  if (probe != nullptr && gap != nullptr && end > first + kHugePage)
    madvise(reinterpret_cast<void*>(first), (end - first) & ~(kHugePage - 1), MADV_HUGEPAGE);
#endif
}

}  // namespace cli
