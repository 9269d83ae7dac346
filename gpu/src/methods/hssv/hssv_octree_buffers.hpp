#pragma once
// The HSSV octree (core octree.hpp) on the GPU: its nodes, a uvec2 per group and its edge IDs
// in one of two encodings:
// - Compressed: each group's ascending IDs in blocks of up to 64, a block being its first ID, a
//   word holding the bit width w of its span (last - first) and its ID count n (w | n << 8), then
//   every ID's offset from the first in w bits, least significant first, in ceil(n w / 32) words.
//   hssv_silhouette.comp.glsl decodes a block with one invocation per ID and no barrier: 1.95
//   bytes per ID on Sponza (LEB128 deltas take 1.3, nibble varints 1.06, but decoding those takes
//   a scan across the work group, four barriers per 64 IDs, which made lavapipe's silhouette
//   stage 3 times slower than brute force; docs/PERFORMANCE.md).
// - Expanded: one uint32 per stored ID, read directly (about twice the memory of Compressed).
#include <cstdint>
#include <vector>

#include "context.hpp"
#include "sombra/gpu/method_options.hpp"
#include "sombra/octree/octree.hpp"

namespace sombra::gpu {

using HssvIds = HssvOptions::Ids;

// The trees of an Octree in one set of buffers: tree 0 is the octree proper, trees 1..6 the faces
// of its outside hierarchy (when it has one), their nodes one after the other.
struct HssvOctreeBuffers {
  // Encodes `octree`, with its outside hierarchy where `withOutside` and it has one, in `encoding`
  // and uploads it (waits for the copies). Throws std::runtime_error when the IDs or groups exceed
  // what 32-bit indices address or the ID buffer exceeds maxStorageBufferRange (idBytes()).
  HssvOctreeBuffers(const Context& context, const Octree& octree, HssvIds encoding, bool withOutside);
  // The bytes of the ID buffer those arguments upload.
  static uint64_t idBytes(const Octree& octree, HssvIds encoding, bool withOutside);

  HssvIds encoding = HssvIds::Compressed;
  uint32_t storedIds = 0;
  std::vector<uint32_t> nodeBase;  // per tree, where its nodes start in nodeFirstGroup
  // The most groups any light can need (one edge range each): the maximum over the lowest nodes of
  // every tree of the groups on the path to its root, whatever their masks.
  uint32_t maxRanges = 0;
  Buffer nodeFirstGroup;  // uint per node of every tree + 1: groups of node n are [first[n], first[n + 1])
  // uvec2 per group and one more: mask | (multiplicity & 0xFF) << 8, where its IDs begin (the
  // word of its first block, compressed, or the ID index, expanded); a group's IDs end where the
  // next one's begin.
  Buffer groups;
  Buffer ids;  // compressed: the blocks; expanded: uint per stored ID

  uint32_t treeCount() const { return uint32_t(nodeBase.size()); }
  uint64_t bytes() const { return nodeFirstGroup.size + groups.size + ids.size; }
};

}  // namespace sombra::gpu
