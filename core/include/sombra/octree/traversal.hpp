#pragma once
// Bottom-up octree traversal (Ch. 7.4): from the light's lowest voxel to the root, SE groups are
// output as they are and PE groups are tested at the light with the reference-edge kernel. Lights
// outside the root box and directional lights traverse the outside hierarchy's face tree the same
// way from their lowest cell. The result equals extractSilhouette(adjacency, light, ReferenceEdge)
// exactly, ascending instance IDs.
#include <cstdint>

#include <glm/glm.hpp>

#include "sombra/octree/instance_planes.hpp"
#include "sombra/octree/octree.hpp"
#include "sombra/silhouette/silhouette.hpp"

namespace sombra {

// How the traversal visits the IDs of the groups on the light's path; the result is the same.
// Groups: one group after another, so consecutive SE stores land all over the set of found edges
// (0.45 MB for Conference). Windows: every SE group advanced through one window of instance IDs at
// a time (their lists are ascending), so that the part of the set being written stays in the
// first-level cache. Measured slower (docs/history/PERFORMANCE-2026-12.md: switching between
// ~1000 cursors per window costs more than the second-level cache misses it saves), so Groups is
// the default.
enum class TraversalOrder { Groups, Windows };

struct TraversalCounts {
  uint32_t potential = 0;            // PE IDs read and tested
  uint32_t silhouette = 0;           // SE IDs read
  uint32_t potentialSilhouette = 0;  // PE that turned out to have a non-zero multiplicity
};

class OctreeExtractor {
 public:
  // `octree` must have been built from `adjacency`; both must outlive the extractor. Every kernel
  // returns the same silhouette: Scalar is plain C++; Simd tests PE instances a vector at a time
  // (Highway, their planes gathered) and drains the result with vectors; Threads is Simd with the
  // groups on the light's path split among oneTBB tasks (in TraversalOrder::Groups; with Windows it
  // runs as Simd), and OpenCl runs as Simd. `order` changes only the speed.
  OctreeExtractor(const Octree& octree, const EdgeAdjacency& adjacency,
                  SilhouetteKernel kernel = SilhouetteKernel::Simd, TraversalOrder order = TraversalOrder::Groups);

  // True when the light is a point light (w == 1) inside the octree's closed root box.
  bool covers(const glm::vec4& light) const;
  // True when the outside hierarchy holds the light (OutsideGeometry::cell()): a point light
  // outside the root box or a directional light, within its magnitudes, if it was built.
  bool coversOutside(const glm::vec4& light) const;

  // The silhouette towards any light: octree traversal where covers(light), traversal of the
  // outside hierarchy where coversOutside(light), brute force otherwise. The overload with `out`
  // reuses its storage.
  Silhouette extract(const glm::vec4& light, TraversalCounts* counts = nullptr) const;
  void extract(const glm::vec4& light, Silhouette& out, TraversalCounts* counts = nullptr) const;

  const Octree& octree() const { return octree_; }
  const InstancePlanes& planes() const { return planes_; }
  SilhouetteKernel kernel() const { return kernel_; }
  TraversalOrder order() const { return order_; }

 private:
  const Octree& octree_;
  const EdgeAdjacency& adjacency_;
  SilhouetteKernel kernel_;
  TraversalOrder order_;
  InstancePlanes planes_;
};

}  // namespace sombra
