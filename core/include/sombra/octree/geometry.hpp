#pragma once
// Where the voxels of an HSSV octree are and how they are numbered (Ch. 7.2, 7.4, Alg. 13).
//
// Numbering. The octree is complete and stored level by level: level l has 8^l nodes, starting at
// levelOffset(l) = (8^l - 1) / 7, so the root is node 0. Inside a level nodes are in Morton order
// (Alg. 13: bit i of the x, y, z voxel coordinate goes to bit 3i, 3i+1, 3i+2), which makes the
// children of node n the nodes 8n+1 .. 8n+8 and gives Eq. 7.2 / 7.3 for parent and child slot.
// Child slot bit 0 is the upper half in x, bit 1 in y, bit 2 in z.
#include <cstdint>
#include <optional>

#include <glm/glm.hpp>

#include "sombra/octree/parameters.hpp"
#include "sombra/scene/scene.hpp"

namespace sombra {

// A closed box, centre and half extent, in double.
struct VoxelBox {
  glm::dvec3 center{0.0};
  glm::dvec3 half{0.0};
};

class OctreeGeometry {
 public:
  OctreeGeometry() = default;
  // The root is the scene AABB scaled by parameters.scale around its centre. An axis thinner than
  // 1/8 of the widest is widened to that, so flat scenes still get a volume. `bounds` must not be
  // empty; parameters must be valid.
  OctreeGeometry(const Bounds& bounds, uint32_t depth, float scale);
  // For reading a stored octree: the root box itself.
  OctreeGeometry(const glm::dvec3& rootMin, const glm::dvec3& rootMax, uint32_t depth);

  uint32_t depth() const { return depth_; }
  const glm::dvec3& rootMin() const { return rootMin_; }
  const glm::dvec3& rootMax() const { return rootMax_; }

  static uint64_t levelOffset(uint32_t level) { return ((uint64_t{1} << (3 * level)) - 1) / 7; }
  uint64_t nodeCount() const { return levelOffset(depth_ + 1); }
  uint64_t lowestLevelCount() const { return uint64_t{1} << (3 * depth_); }
  static uint64_t parent(uint64_t node) { return (node - 1) / 8; }                // Eq. 7.2
  static uint32_t childSlot(uint64_t node) {                                      // Eq. 7.3
    return static_cast<uint32_t>(node - (8 * parent(node) + 1));
  }
  static uint64_t child(uint64_t node, uint32_t slot) { return 8 * node + 1 + slot; }
  static uint32_t levelOf(uint64_t node);

  // Integer voxel coordinates of a node within its level (each in [0, 2^level)).
  static glm::uvec3 coordinates(uint64_t node);

  // The node's box exactly as partitioned (no margin).
  VoxelBox box(uint64_t node) const;
  // Every classification is made for the box grown by this much on each side, so that a light the
  // rounding of lowestVoxel() puts into a neighbouring voxel is still inside the box that voxel was
  // classified for. It is 2^-20 of the largest root extent, far above double rounding there.
  double margin() const { return margin_; }

  // Alg. 13: the lowest-level node holding the point (w must be 1), or nullopt when it is outside
  // the closed root box or not finite. A point on a boundary between voxels belongs to the one
  // above it on each axis (Eq. 7.1, half-open [A, B)); on the root's max faces to the last voxel.
  // The index is computed in double; where its rounding picks the neighbour instead, the point is
  // still within margin() of that voxel, so either choice gives the exact silhouette.
  std::optional<uint64_t> lowestVoxel(const glm::vec3& position) const;

 private:
  uint32_t depth_ = 0;
  glm::dvec3 rootMin_{0.0}, rootMax_{0.0};
  double margin_ = 0.0;
};

}  // namespace sombra
