#pragma once
// A BVH over a scene's triangles in the layout the tile kernels traverse (tile_kernels.hpp):
// nodes of up to 8 children whose boxes are stored axis by axis, 8 lanes each, so that one tile's
// frustum is tested against all children at once; leaves of up to kMaxLeafSize consecutive
// triangles of one array in leaf order, 64 bytes each. Built by Embree's BVH builder
// (rtcBuildBVH, SAH).
#include <cstdint>
#include <vector>

#include "sombra/scene/scene.hpp"

namespace sombra {

class TriangleBvh {
 public:
  static constexpr uint32_t kWidth = 8;
  static constexpr uint32_t kMaxLeafSize = 8;
  // Deepest path from the root (the traversal stacks hold kWidth * kMaxDepth entries).
  static constexpr uint32_t kMaxDepth = 48;
  // A child reference: an inner node's index, or a leaf (kLeafBit set): the index of its first
  // triangle and their number.
  static constexpr uint32_t kLeafBit = 1u << 31;
  static constexpr uint32_t kCountShift = 27;
  static constexpr uint32_t kFirstMask = (1u << kCountShift) - 1u;

  struct alignas(64) Node {
    // Unused slots have the empty box (lower +inf, upper -inf), which no frustum meets.
    float lower[3][kWidth];
    float upper[3][kWidth];
    uint32_t child[kWidth];
  };

  static constexpr uint32_t kNoTriangle = ~0u;
  // One triangle: its corners as the scene stores them, its scene index, its normal
  // n = (v1 - v0) x (v2 - v0) computed in double and rounded to float, and a bound on
  // |float n - exact n| per component.
  struct alignas(64) Triangle {
    float corner[3][3];
    uint32_t id;
    float normal[3];
    float normalError;
    float unused[2];
  };

  // Every triangle of the scene whose corners are not collinear (exactly, by CGAL's predicate);
  // collinear ones have no interior and can neither be hit nor occlude. Also records for each
  // triangle the lowest index of a triangle with the same three corners (any order), so that a
  // sample never counts an exact duplicate of its own triangle. Throws std::runtime_error on an
  // Embree error.
  explicit TriangleBvh(const Scene& scene);

  bool empty() const { return nodes_.empty(); }
  const Node* nodes() const { return nodes_.data(); }
  const Triangle* triangles() const { return triangles_.data(); }
  // Lowest index of a triangle with the same corners as scene triangle t.
  const uint32_t* duplicateClass() const { return duplicateClass_.data(); }
  uint32_t nodeCount() const { return uint32_t(nodes_.size()); }
  uint32_t leafCount() const { return leafCount_; }
  uint32_t triangleCount() const { return uint32_t(triangles_.size()); }
  uint32_t sceneTriangleCount() const { return uint32_t(duplicateClass_.size()); }
  double buildSeconds() const { return buildSeconds_; }

  static bool isLeaf(uint32_t ref) { return (ref & kLeafBit) != 0; }
  static uint32_t leafFirst(uint32_t ref) { return ref & kFirstMask; }
  static uint32_t leafSize(uint32_t ref) { return ((ref & ~kLeafBit) >> kCountShift) + 1; }

 private:
  std::vector<Node> nodes_;  // nodes_[0] is the root
  std::vector<Triangle> triangles_;
  uint32_t leafCount_ = 0;
  std::vector<uint32_t> duplicateClass_;
  double buildSeconds_ = 0.0;
};

}  // namespace sombra
