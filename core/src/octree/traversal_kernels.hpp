#pragma once
// The Highway (SIMD, dynamic dispatch) parts of the octree traversal's Simd kernel.
#include <cstddef>
#include <cstdint>

#include <glm/glm.hpp>

#include "ascending_edges.hpp"
#include "sombra/octree/instance_planes.hpp"

namespace sombra::octree_kernels {

// A group on the light's path: its ID blocks (id_blocks.hpp), how many IDs, and its multiplicity
// (0: PE).
struct PathGroup {
  const uint8_t* bytes;
  uint32_t count;
  int8_t multiplicity;
};

// Adds the groups' instances to the set: an SE group's with its multiplicity, a PE group's with
// planes.multiplicity(id, light), rounded exactly like it (planes gathered per lane, Mul and Add
// in facing()'s order). Returns how many PE instances are silhouette.
uint32_t addPathGroups(const PathGroup* groups, size_t count, const InstancePlanes& planes, const glm::vec4& light,
                       int8_t* multiplicities);

// AscendingEdges::drain() with vectors: the same values, written to out, which must have room for
// every added edge plus 16 (the tail of the last vector store may land there).
size_t drainAscending(AscendingEdges& edges, uint32_t* out, uint32_t bpm);

}  // namespace sombra::octree_kernels
