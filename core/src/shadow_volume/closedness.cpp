#include "sombra/shadow_volume/closedness.hpp"

#include <array>
#include <bit>
#include <cstdlib>
#include <vector>

#include <tbb/parallel_sort.h>

namespace sombra {
namespace {

using CornerBits = std::array<uint32_t, 4>;

CornerBits bitsOf(const glm::vec4& v) {
  return {std::bit_cast<uint32_t>(v.x), std::bit_cast<uint32_t>(v.y), std::bit_cast<uint32_t>(v.z),
          std::bit_cast<uint32_t>(v.w)};
}

// An undirected edge as (smaller corner, larger corner) and +1 if it was used from the smaller.
struct EdgeUse {
  CornerBits lo, hi;
  int direction;
  bool sameEdge(const EdgeUse& o) const { return lo == o.lo && hi == o.hi; }
  bool operator<(const EdgeUse& o) const { return lo != o.lo ? lo < o.lo : hi < o.hi; }
};

void addEdges(const std::vector<HomogeneousTriangle>& triangles, std::vector<EdgeUse>& uses) {
  for (const HomogeneousTriangle& t : triangles) {
    for (int k = 0; k < 3; ++k) {
      const CornerBits from = bitsOf(t[k]), to = bitsOf(t[(k + 1) % 3]);
      if (from == to) continue;
      if (from < to)
        uses.push_back({from, to, 1});
      else
        uses.push_back({to, from, -1});
    }
  }
}

}  // namespace

uint64_t countUnmatchedEdges(const ShadowVolumeGeometry& volume) {
  std::vector<EdgeUse> uses;
  uses.reserve(3 * (volume.sides.size() + volume.lightCaps.size() + volume.darkCaps.size()));
  addEdges(volume.sides, uses);
  addEdges(volume.lightCaps, uses);
  addEdges(volume.darkCaps, uses);
  tbb::parallel_sort(uses.begin(), uses.end());
  uint64_t unmatched = 0;
  for (size_t i = 0; i < uses.size();) {
    int64_t balance = 0;
    size_t j = i;
    for (; j < uses.size() && uses[j].sameEdge(uses[i]); ++j) balance += uses[j].direction;
    unmatched += static_cast<uint64_t>(std::llabs(balance));
    i = j;
  }
  return unmatched;
}

}  // namespace sombra
