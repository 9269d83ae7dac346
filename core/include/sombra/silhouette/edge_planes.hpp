#pragma once
// The plane data every ReferenceEdge kernel reads (scalar, SIMD and threads read the same bytes):
// AoSoA blocks of kLanes edge instances. Block b holds, for each slot s in [0, slotCount()), the
// components x, y, z, w of the slot-s plane of its kLanes instances, kLanes floats each:
//   block(b)[(s * 4 + c) * kLanes + lane].
// A slot's plane is the adjacent triangle's plane multiplied by its oppositeOrder, so that
// facing(plane, light) is directly that triangle's contribution to the multiplicity of A->B
// (negation is exact, so the sign is bit for bit the negated facing). Unused slots and the
// padding lanes after the last instance hold zero planes, which contribute 0.
#include <cstddef>
#include <cstdint>

#include <hwy/aligned_allocator.h>

#include "sombra/topology/adjacency.hpp"

namespace sombra {

// The largest opposite-vertex count of any instance: the slots a plane block needs.
uint32_t maxOppositesPerInstance(const EdgeAdjacency& adjacency);

// Writes the slot planes of `instance` into lane `lane` of the plane block at `block` (the layout
// above; its slots must be at least the instance's opposites). Shared by EdgePlanes and the edge
// clusters' copy of the planes (sombra/octree/cluster_search.hpp), so both hold the same bits.
void storeInstancePlanes(const EdgeAdjacency& adjacency, uint32_t instance, float* block, uint32_t lane);

class EdgePlanes {
 public:
  static constexpr uint32_t kLanes = 16;

  // Built in parallel (oneTBB); slotCount() is maxOppositesPerInstance(adjacency). Throws
  // std::length_error if the instance IDs do not fit the Alg. 14 encoding next to
  // bitsPerMultiplicity(adjacency.maxOppositeVertices) bits.
  explicit EdgePlanes(const EdgeAdjacency& adjacency);

  uint32_t instanceCount() const { return instanceCount_; }
  size_t blockCount() const { return blockCount_; }
  uint32_t slotCount() const { return slotCount_; }
  uint32_t bitsPerMultiplicity() const { return bitsPerMultiplicity_; }

  // slotCount() * 4 * kLanes floats, 64-byte aligned.
  const float* block(size_t b) const { return data_.get() + b * floatsPerBlock(); }
  size_t floatsPerBlock() const { return size_t{slotCount_} * 4 * kLanes; }
  // What one pass of a kernel reads.
  size_t bytes() const { return blockCount_ * floatsPerBlock() * sizeof(float); }

 private:
  uint32_t instanceCount_ = 0;
  size_t blockCount_ = 0;
  uint32_t slotCount_ = 0;
  uint32_t bitsPerMultiplicity_ = 0;
  hwy::AlignedFreeUniquePtr<float[]> data_;
};

}  // namespace sombra
