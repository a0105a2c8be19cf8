#include "io/detail/HugePages.h"

#include <cstdint>

#if defined(__linux__)
#include <sys/mman.h>
#endif

namespace md::io::detail {

void adviseHugePages(void* p, std::size_t bytes) {
#if defined(__linux__) && defined(MADV_HUGEPAGE)
  constexpr std::size_t kHuge = std::size_t{2} << 20, kMin = 2 * kHuge;
  if (!p || bytes < kMin) return;
  // madvise needs a page-aligned start; whole huge pages only.
  const auto a = reinterpret_cast<std::uintptr_t>(p);
  const std::uintptr_t start = (a + kHuge - 1) / kHuge * kHuge, end = (a + bytes) / kHuge * kHuge;
  if (end > start) madvise(reinterpret_cast<void*>(start), end - start, MADV_HUGEPAGE);
#else
  (void)p;
  (void)bytes;
#endif
}

}  // namespace md::io::detail
