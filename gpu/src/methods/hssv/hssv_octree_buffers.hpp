#pragma once
// The HSSV octree (core octree.hpp) on the GPU: its nodes, a uvec2 per group and its edge IDs
// in one of two encodings:
// - Compressed: each group's delta-coded IDs (as the octree codes them: ID - previous - 1, the
//   first from -1) as nibble varints, 3 payload bits and a continuation bit each, least
//   significant first, eight nibbles per uint, groups back to back. 29% of Sponza's deltas
//   are 0, so this takes 1.06 bytes per ID where the octree's byte varints take 1.31.
//   hssv_silhouette.comp.glsl decodes a group up to 64 IDs at a time in parallel.
// - Expanded: one uint32 per stored ID, read directly (about 2.7 times the memory on Sponza).
#include <cstdint>

#include "context.hpp"
#include "sombra/gpu/method_options.hpp"
#include "sombra/octree/octree.hpp"

namespace sombra::gpu {

using HssvIds = HssvOptions::Ids;

struct HssvOctreeBuffers {
  // Encodes `octree` in `encoding` and uploads it (waits for the copies). Throws
  // std::runtime_error when the IDs or groups exceed what 32-bit indices address.
  HssvOctreeBuffers(const Context& context, const Octree& octree, HssvIds encoding);

  HssvIds encoding = HssvIds::Compressed;
  uint32_t depth = 0;
  uint32_t storedIds = 0;
  // The most groups any light in the root box can need (one edge range each): the maximum over
  // the lowest voxels of the groups on the path to the root, whatever their masks.
  uint32_t maxRanges = 0;
  Buffer nodeFirstGroup;  // uint per node + 1: groups of node n are [first[n], first[n + 1])
  // uvec2 per group and one more: mask | (multiplicity & 0xFF) << 8, where its IDs begin (the
  // nibble index, compressed, or the ID index, expanded); a group's IDs end where the next one's begin.
  Buffer groups;
  Buffer ids;  // compressed: the nibble varints, eight per uint; expanded: uint per stored ID

  uint64_t bytes() const { return nodeFirstGroup.size + groups.size + ids.size; }
};

}  // namespace sombra::gpu
