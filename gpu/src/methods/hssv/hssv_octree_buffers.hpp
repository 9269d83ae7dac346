#pragma once
// The HSSV octree (core octree.hpp) on the GPU, re-encoded for random access: the delta-coded
// varint IDs are decoded to one uint32 per stored ID, so that every invocation of the processing
// kernel reads its own ID without decoding the ones before it.
#include <cstdint>

#include "context.hpp"
#include "sombra/octree/octree.hpp"

namespace sombra::gpu {

// IDs per edge range: one range is one work group of hssv_silhouette.comp.glsl (its
// local_size_x) and hssv_ranges.comp.glsl splits groups into ranges of at most this many.
inline constexpr uint32_t kHssvRangeIds = 64;

struct HssvOctreeBuffers {
  // Uploads `octree` (waits for the copies).
  HssvOctreeBuffers(const Context& context, const Octree& octree);

  uint32_t depth = 0;
  uint32_t storedIds = 0;
  // The most edge ranges any light in the root box can need: the maximum over the lowest voxels
  // of the ranges of all groups on the path to the root, whatever their masks.
  uint32_t maxRanges = 0;
  Buffer nodeFirstGroup;  // uint per node + 1: groups of node n are [first[n], first[n + 1])
  Buffer groups;          // uvec4 per group: mask | (multiplicity & 0xFF) << 8, ID count, first ID index, 0
  Buffer ids;             // uint per stored ID, each group's ascending

  uint64_t bytes() const { return nodeFirstGroup.size + groups.size + ids.size; }
};

}  // namespace sombra::gpu
