#include "sombra/util/huge_pages.hpp"

#include <sys/mman.h>

#include <algorithm>
#include <cstring>
#include <new>

namespace sombra {

void* allocateHugePages(size_t bytes) {
  constexpr size_t kHugePage = size_t{2} << 20;
  const size_t size = (std::max<size_t>(bytes, 1) + kHugePage - 1) / kHugePage * kHugePage;
  void* const p = std::aligned_alloc(kHugePage, size);
  if (!p) throw std::bad_alloc();
  // Before the first touch, so that the pages are huge from the start; a hint that may fail.
  madvise(p, size, MADV_HUGEPAGE);
  std::memset(p, 0, size);
  return p;
}

}  // namespace sombra
