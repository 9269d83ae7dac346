#pragma once
// The silhouette from the edge clusters (edge_clusters.hpp) on the CPU, for any light: the
// clusters' boxes tested a vector of clusters at a time; in each cluster not skipped, the boxes of
// its four blocks of 16 instances (bounded the same way, built here), four blocks a vector; then
// the instances of the blocks not skipped streamed through brute force's SIMD kernel (Highway,
// dynamic dispatch) from a copy of their planes in cluster order, each cluster's 64 instances
// contiguous as four EdgePlanes blocks. The planes are brute force's (oppositeOrder times the
// triangle's plane, one slot per opposite), so every tested instance gets brute force's
// multiplicity bit for bit, and a skipped cluster or block holds only multiplicity-0 instances
// (the bound's proof). The result equals extractSilhouette(adjacency, light, ReferenceEdge):
// ascending instance IDs.
//
// Memory: a bounded cluster 64 * (2 * 16 + 4) bytes of planes and instance IDs, 64 of its boxes
// and 256 of its blocks' (41 bytes per instance; brute force's EdgePlanes 32 for two slots); an
// unbounded one 64 * (16 S + 4) bytes, S the most opposites of its instances; and one byte per
// instance of the calling thread's set of found edges.
#include <cstddef>
#include <cstdint>

#include <glm/glm.hpp>
#include <hwy/aligned_allocator.h>

#include "sombra/silhouette/silhouette.hpp"
#include "sombra/topology/adjacency.hpp"
#include "sombra/util/huge_pages.hpp"

namespace sombra {

struct ClusterCounts {
  uint32_t bounded = 0;  // clusters with a bound
  uint32_t skipped = 0;  // of them, those their boxes skipped for the light
  uint32_t tested = 0;   // clusters whose blocks were tested, the unbounded ones included
};

class ClusterExtractor {
 public:
  // Keeps a reference: the adjacency must outlive the extractor and stay unchanged. Throws
  // std::length_error where its instance IDs do not fit the Alg. 14 encoding or an instance has
  // more than 127 opposites (the set's multiplicities are bytes).
  explicit ClusterExtractor(const EdgeAdjacency& adjacency);

  // The silhouette towards `light`; throws std::invalid_argument for a light that is not finite or
  // has w < 0, as brute force does. The overload with `out` reuses its storage.
  Silhouette extract(const glm::vec4& light, ClusterCounts* counts = nullptr) const;
  void extract(const glm::vec4& light, Silhouette& out, ClusterCounts* counts = nullptr) const;

  uint32_t clusterCount() const { return clusterCount_; }
  uint32_t boundedClusters() const { return boundedClusters_; }
  size_t bytes() const;

 private:
  const EdgeAdjacency& adjacency_;
  uint32_t bitsPerMultiplicity_ = 0;
  uint32_t clusterCount_ = 0;
  uint32_t boundedClusters_ = 0;
  uint32_t otherSlots_ = 0;  // slots per instance of the unbounded clusters
  // Per cluster four EdgePlanes blocks (2 slots in a bounded cluster, otherSlots_ in the others),
  // the bounded clusters first.
  HugePagesArray<float> planes_;
  hwy::AlignedFreeUniquePtr<uint32_t[]> ids_;  // per slot its instance (0 in an empty slot)
  // The bounded clusters' boxes by coefficient: row 4 j + k holds coefficient k of box j (q0's
  // minimum, q0's maximum, q1's minimum, q1's maximum) of every cluster, boundStride_ floats a row.
  hwy::AlignedFreeUniquePtr<float[]> bounds_;
  size_t boundStride_ = 0;
  // Per bounded cluster the same 16 rows for each of its four blocks of 16 instances: 16 * 4
  // floats, row r of block b at 4 r + b.
  hwy::AlignedFreeUniquePtr<float[]> blockBounds_;
};

}  // namespace sombra
