#pragma once
// The compact HSSV octree: per node, groups of edge instance IDs under an 8-bit child mask
// (Fig. 7.6), each group either potentially silhouette (PE) or guaranteed silhouette (SE) with one
// multiplicity. A group of node n applies to lights in the children of n whose slot bit is set in
// its mask; lowest-level nodes only hold mask 0xFF (the whole voxel). For any light in the root box,
// every edge instance is in at most one group on the path from its lowest voxel to the root.
//
// Storage: the IDs of a group ascend and are delta coded in blocks of 16 of one bit width each
// (id_blocks.hpp), so a typical ID takes 1-2 bytes instead of the thesis' 4. idBytes ends with
// kIdBytesPadding bytes after the last group, so that decoding may read a word past it.
#include <cstdint>
#include <vector>

#include <array>

#include "sombra/octree/geometry.hpp"
#include "sombra/octree/outside_geometry.hpp"
#include "sombra/octree/parameters.hpp"

namespace sombra {

inline constexpr uint64_t kIdBytesPadding = 8;

struct OctreeGroup {
  uint8_t mask = 0;          // child slots it applies to; 0xFF: the whole node
  int8_t multiplicity = 0;   // 0: PE, tested at the light; else SE with this multiplicity
  uint16_t reserved = 0;
  uint32_t count = 0;        // IDs in the group, >= 1
  uint64_t byteOffset = 0;   // first byte of its ID blocks in Octree::idBytes
};

// One face tree of the outside hierarchy, stored like the octree's nodes (same group semantics:
// a group of node n applies to the cells of the children of n whose slot bit is set in its mask).
struct OutsideFaceTree {
  std::vector<uint64_t> nodeFirstGroup;  // OutsideGeometry::nodeCount() + 1 entries
  std::vector<OctreeGroup> groups;
  std::vector<uint8_t> idBytes;          // with kIdBytesPadding bytes at the end
};

// Cells for lights outside the root box and directional lights (outside_geometry.hpp); absent when
// geometry.depth() == 0 (faces then empty).
struct OutsideHierarchy {
  OutsideGeometry geometry;
  std::array<OutsideFaceTree, 6> faces;

  uint64_t storedIds() const;
  uint64_t bytes() const;
};

struct Octree {
  OctreeParameters parameters;
  OctreeGeometry geometry;
  uint32_t instanceCount = 0;
  uint32_t bitsPerMultiplicity = 0;          // of the SE IDs it outputs (Alg. 14)
  std::vector<uint64_t> nodeFirstGroup;      // groups of node n: [nodeFirstGroup[n], nodeFirstGroup[n+1])
  std::vector<OctreeGroup> groups;
  std::vector<uint8_t> idBytes;

  OutsideHierarchy outside;  // parameters.outsideDepth > 0 only

  uint64_t storedIds() const;  // of the octree proper, without the outside hierarchy
  // The octree's own memory: nodes, groups and IDs (the instance planes are shared with brute
  // force), without the outside hierarchy (outside.bytes()).
  uint64_t bytes() const {
    return nodeFirstGroup.size() * sizeof(uint64_t) + groups.size() * sizeof(OctreeGroup) + idBytes.size();
  }
};

}  // namespace sombra
