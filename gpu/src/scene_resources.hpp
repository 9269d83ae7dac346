#pragma once
// Everything that depends only on the scene, made once and shared by every method and frame: the
// edge adjacency (per opposite-vertex limit), its GPU buffers, HSSV octrees, the closed parts, the
// exact referee, and the uploaded positions, triangles and triangle colours. Methods ask for what
// they need; the first ask builds it. The renderer keeps one SceneResources while the scene's
// content stays the same, so `compare` builds the adjacency once for all its methods.
//
// Everything here is in the scene's local frame (toLocalFrame(), local_frame.hpp): a model far
// from the origin (CAD coordinates of 10^5..10^7) renders with the precision of one at the origin,
// and translating scene, camera and lights together changes nothing. The renderer moves cameras
// and lights into this frame (frame().toLocal) and G-buffer positions out of it.
#include <cstdint>
#include <map>
#include <memory>
#include <span>
#include <tuple>
#include <utility>
#include <vector>

#include "adjacency_buffers.hpp"
#include "context.hpp"
#include "sombra/octree/octree.hpp"
#include "sombra/octree/parameters.hpp"
#include "sombra/reference/exact_referee.hpp"
#include "sombra/scene/local_frame.hpp"
#include "sombra/scene/scene.hpp"
#include "sombra/scene/triangle_tree.hpp"
#include "sombra/topology/adjacency.hpp"
#include "sombra/topology/closed_parts.hpp"

namespace sombra::gpu {

class SceneResources {
 public:
  // Copies the scene's geometry and uploads it (waits for the copies). `context` must outlive this
  // object; references it hands out stay valid as long as it lives.
  SceneResources(const Context& context, const Scene& scene);

  // A hash of the scene's positions, triangles and mesh colours: equal for equal content.
  static uint64_t fingerprint(const Scene& scene);
  static uint64_t fingerprint(std::span<const glm::vec3> positions, const Scene& topology);

  // Moves the scene's positions to `world` (world coordinates, one per stored position, the same
  // triangles), kept in this object's local frame: the positions buffer keeps its handle and
  // takes the new content; bounds, coordinate scale and fingerprint are recomputed and the
  // triangle tree rebuilt if it was built; every adjacency built so far is built again in place
  // (its welded order follows the positions: the references to it stay valid) and its buffers
  // rewritten in place where the new one has their counts (AdjacencyBuffers::rewrite(), else made
  // again into the same object, new handles: adjacencyInPlace() says which); the octrees, overlap
  // bounds, the referee and the closed parts are dropped, built again on their next ask, so
  // whatever holds an octree or the closed parts, or adjacency buffers when !adjacencyInPlace(),
  // must let go of them (positionsMoved()) or be built again (a method is made again). The
  // caller must have waited for every frame using these resources. Throws std::invalid_argument
  // as checkPositions().
  void updatePositions(std::span<const glm::vec3> world);
  // After updatePositions(): whether every adjacency's buffers kept their handles (true where
  // none were made).
  bool adjacencyInPlace() const { return adjacencyInPlace_; }
  // Throws std::invalid_argument unless `world` holds `count` finite positions.
  static void checkPositions(std::span<const glm::vec3> world, size_t count);
  uint64_t fingerprint() const { return fingerprint_; }

  // The scene in the local frame, and the frame.
  const Scene& scene() const { return frame_.scene; }
  const LocalFrame& frame() const { return frame_; }
  const Bounds& bounds() const { return bounds_; }
  // Largest absolute local coordinate: the scale of the rounding of points on the scene.
  float coordinateScale() const { return coordinateScale_; }

  const EdgeAdjacency& adjacency(uint32_t maxOppositeVertices = AdjacencyOptions{}.maxOppositeVertices);
  const AdjacencyBuffers& adjacencyBuffers(uint32_t maxOppositeVertices = AdjacencyOptions{}.maxOppositeVertices);
  // Built without log output or progress bar.
  const Octree& octree(const OctreeParameters& parameters);
  // volumeOverlapBound() of the scene and `light`, computed once per light (the last few kept).
  uint32_t volumeOverlapBound(const glm::vec4& light);
  // The triangles' bounding-box tree (the near plane, z-pass's check of the camera).
  const TriangleTree& triangleTree();
  // The exact referee of the scene as given, in world coordinates (the local positions moved
  // back, which is exact), built on first use: it re-decides the pixels a method doubts.
  const ExactReferee& referee();
  // The closed parts of the scene in world coordinates (as the referee decides), built on first use
  // and dropped by updatePositions().
  const ClosedParts& closedParts();

  // vec3 per stored position; uvec3 per triangle (vertex, index and storage buffer; inputs of
  // acceleration structure builds where the device has them).
  const Buffer& positions() const { return positions_; }
  const Buffer& triangles() const { return triangles_; }
  uint32_t triangleCount() const { return uint32_t(frame_.scene.triangles.size()); }
  // Linear RGBA8 base colour per triangle (storage buffer).
  const Buffer& triangleColors() const { return colors_; }
  uint64_t geometryBytes() const { return positions_.size + triangles_.size + colors_.size; }

 private:
  using OctreeKey = std::tuple<uint32_t, float, int, uint32_t, uint32_t, float>;

  // The scene with its local positions moved back to world coordinates (exact).
  Scene worldScene() const;

  const Context& context_;
  uint64_t fingerprint_;
  LocalFrame frame_;
  Bounds bounds_;
  float coordinateScale_ = 0.0f;
  Buffer positions_;
  Buffer triangles_;
  Buffer colors_;
  std::map<uint32_t, std::unique_ptr<EdgeAdjacency>> adjacency_;
  std::map<uint32_t, std::unique_ptr<AdjacencyBuffers>> adjacencyBuffers_;
  bool adjacencyInPlace_ = true;
  std::map<OctreeKey, std::unique_ptr<Octree>> octrees_;
  std::unique_ptr<TriangleTree> triangleTree_;
  std::vector<std::pair<glm::vec4, uint32_t>> overlapBounds_;  // most recent last
  std::unique_ptr<ExactReferee> referee_;
  std::unique_ptr<ClosedParts> closedParts_;
};

}  // namespace sombra::gpu
