#include "foa/plugins/geometric/huge_page_allocator.h"

#include <cstdlib>

#ifdef __linux__
#include <sys/mman.h>
#endif

namespace foa::plugins::internal {

void* AllocateLarge(std::size_t bytes) {
  constexpr std::size_t kHugePage = std::size_t{2} << 20;
  void* memory = nullptr;
  if (bytes < kHugePage) {
    memory = std::malloc(bytes > 0 ? bytes : 1);
  } else {
    // aligned_alloc wants a multiple of the alignment.
    const std::size_t rounded = (bytes + kHugePage - 1) / kHugePage * kHugePage;
    memory = std::aligned_alloc(kHugePage, rounded);
#ifdef __linux__
    // A hint: its failure leaves ordinary pages.
    if (memory != nullptr) madvise(memory, rounded, MADV_HUGEPAGE);
#endif
  }
  if (memory == nullptr) throw std::bad_alloc();
  return memory;
}

void FreeLarge(void* memory) noexcept { std::free(memory); }

}  // namespace foa::plugins::internal
