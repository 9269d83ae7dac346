#pragma once
// Zeroed memory in whole 2 MiB pages that the kernel is asked (madvise) to back with transparent
// huge pages: for large tables read at scattered places, where 4 KiB pages would cost a TLB miss
// and a page walk on nearly every read (the octree's instance planes: 189 MB on spheres:64x64).
// Where the kernel declines, the memory is ordinary pages and only slower.
#include <cstddef>
#include <cstdlib>
#include <memory>

namespace sombra {

struct HugePagesFree {
  void operator()(void* p) const { std::free(p); }
};

template <class T>
using HugePagesArray = std::unique_ptr<T[], HugePagesFree>;

// At least `bytes` bytes (one page for 0), 2 MiB aligned, all zero; throws std::bad_alloc.
void* allocateHugePages(size_t bytes);

template <class T>
HugePagesArray<T> allocateHugePagesArray(size_t count) {
  return HugePagesArray<T>(static_cast<T*>(allocateHugePages(count * sizeof(T))));
}

}  // namespace sombra
