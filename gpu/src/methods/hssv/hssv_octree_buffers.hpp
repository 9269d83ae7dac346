#pragma once
// The HSSV octree (core octree.hpp) on the GPU. Its groups are cut into chunks of at most
// kHssvRangeIds IDs, one work group of hssv_silhouette.comp.glsl each, and the IDs come in one of
// two encodings:
// - Compressed: the octree's own delta-coded varint bytes, with a table of where each chunk
//   starts (byte offset, the ID before its first); the kernel decodes a chunk in parallel.
// - Expanded: one uint32 per stored ID, read directly (about 2.5 times the memory on Sponza).
#include <cstdint>
#include <string>

#include "context.hpp"
#include "sombra/octree/octree.hpp"

namespace sombra::gpu {

// IDs per edge range: one range is one work group of hssv_silhouette.comp.glsl (its
// local_size_x) and hssv_ranges.comp.glsl splits groups into ranges of at most this many.
inline constexpr uint32_t kHssvRangeIds = 64;

enum class HssvIds { Compressed, Expanded };

// Throws InputError("--hssv-ids", ...) for a spelling other than compressed or expanded.
HssvIds parseHssvIds(const std::string& spelling);

// Bytes of the buffers HssvOctreeBuffers would upload for `octree`, computed without decoding.
uint64_t hssvOctreeBytes(const Octree& octree, HssvIds encoding);

struct HssvOctreeBuffers {
  // Uploads `octree` in `encoding` (waits for the copies).
  HssvOctreeBuffers(const Context& context, const Octree& octree, HssvIds encoding);

  HssvIds encoding = HssvIds::Compressed;
  uint32_t depth = 0;
  uint32_t storedIds = 0;
  // The most edge ranges any light in the root box can need: the maximum over the lowest voxels
  // of the ranges of all groups on the path to the root, whatever their masks.
  uint32_t maxRanges = 0;
  Buffer nodeFirstGroup;  // uint per node + 1: groups of node n are [first[n], first[n + 1])
  // uvec4 per group: mask | (multiplicity & 0xFF) << 8, ID count, first chunk (compressed) or
  // first ID index (expanded), 0
  Buffer groups;
  // Compressed: uvec2 per chunk (byte offset of its first varint, the ID before it: ~0u at the
  // start of a group) and one more whose byte offset ends the last chunk; chunks in group order,
  // so a chunk's bytes end where the next one's start. Expanded: one unused element.
  Buffer chunks;
  // Compressed: the octree's idBytes as uints (little endian), padded to whole uints. Expanded:
  // uint per stored ID, each group's ascending.
  Buffer ids;

  uint64_t bytes() const { return nodeFirstGroup.size + groups.size + chunks.size + ids.size; }
};

}  // namespace sombra::gpu
