#pragma once
// The compact HSSV octree: per node, groups of edge instance IDs under an 8-bit child mask
// (Fig. 7.6), each group either potentially silhouette (PE) or guaranteed silhouette (SE) with one
// multiplicity. A group of node n applies to lights in the children of n whose slot bit is set in
// its mask; lowest-level nodes only hold mask 0xFF (the whole voxel). For any light in the root box,
// every edge instance is in at most one group on the path from its lowest voxel to the root.
//
// Storage: the IDs of a group ascend and are delta coded (ID - previous ID - 1, the first from
// -1) as LEB128 varints, so a typical ID takes 1-2 bytes instead of the thesis' 4. idBytes ends
// with kIdBytesPadding bytes after the last group, so that decoding may read one byte ahead.
#include <cstdint>
#include <vector>

#include "sombra/octree/geometry.hpp"
#include "sombra/octree/parameters.hpp"

namespace sombra {

inline constexpr uint64_t kIdBytesPadding = 4;

struct OctreeGroup {
  uint8_t mask = 0;          // child slots it applies to; 0xFF: the whole node
  int8_t multiplicity = 0;   // 0: PE, tested at the light; else SE with this multiplicity
  uint16_t reserved = 0;
  uint32_t count = 0;        // IDs in the group, >= 1
  uint64_t byteOffset = 0;   // first byte of its varints in Octree::idBytes
};

struct Octree {
  OctreeParameters parameters;
  OctreeGeometry geometry;
  uint32_t instanceCount = 0;
  uint32_t bitsPerMultiplicity = 0;          // of the SE IDs it outputs (Alg. 14)
  std::vector<uint64_t> nodeFirstGroup;      // groups of node n: [nodeFirstGroup[n], nodeFirstGroup[n+1])
  std::vector<OctreeGroup> groups;
  std::vector<uint8_t> idBytes;

  uint64_t storedIds() const;
  // The octree's own memory: nodes, groups and IDs (the instance planes are shared with brute force).
  uint64_t bytes() const {
    return nodeFirstGroup.size() * sizeof(uint64_t) + groups.size() * sizeof(OctreeGroup) + idBytes.size();
  }
};

}  // namespace sombra
