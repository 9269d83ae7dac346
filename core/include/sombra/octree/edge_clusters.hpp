#pragma once
// The edge clusters, a one-level bounding hierarchy of the edge instances for any light: hssv's
// (--hssv-hierarchy clusters, gpu/src/methods/hssv/hssv_edge_clusters.hpp) and the CPU's
// (cluster_search.hpp). An instance with exactly two opposite triangles of non-zero planes p0,
// p1 and order signs o0, o1 has the multiplicity o0 f(p0) + o1 f(p1) = f(q0) - f(q1) with its
// oriented planes q0 = o0 p0, q1 = -o1 p1 (f = facing(), which is odd: the float sum of -p is
// minus that of p under any rounding symmetric in sign), so it is 0 wherever q0 and q1 face the
// light alike; both negated where that makes the largest component of their unit normals' sum
// positive, and the two swapped where that puts q0's normal in the lower cell (16 x 16 cells of
// the octahedral map): the same condition, the multiplicity's sign aside. Instances whose sum is
// 0 (where f(q0) = f(q1) only if both are 0) are left out. Those instances are sorted by the cells of q0 and q1, then by the Morton code of their
// midpoint (10 bits per axis of the scene's box), in runs of kClusterSize, each with two boxes of
// four float coefficients (a, b, c, d): of its q0 planes and of its q1 planes (one box of both
// would hold the origin's side of every crease: a cluster of 90-degree corners would never be
// skipped); then every other instance, in clusters without a bound. Sander et al. 2000 and Johnson and
// Cohen 2001 bound such clusters by normal cones; a box of the float planes is used instead
// because it bounds facing()'s own float sum without an error term.
//
// The bound's proof: facing(plane, L) sums s = ((a*x + b*y) + c*z) + d*w, each product and sum
// rounded once (precise on the GPU, -ffp-contract=off on the CPU). Rounding (to nearest, towards
// zero, and flushing subnormals to zero, applied alike to the bound's and the instances' float
// operations) is monotone, so each rounded product is at least the rounded min(lo_k * L_k,
// hi_k * L_k) over the box [lo, hi], and each rounded sum of such lower bounds is at most the sum
// of what it bounds: the same four products and three sums on the bounds give a float `low` <= s
// for every plane in the box (and `high` >= s alike). low > 0 in both boxes proves f(q0) = f(q1)
// = +1 for every instance of the cluster, high < 0 in both -1; overflow makes a bound infinite or
// NaN, which proves neither. Every instance of such a cluster has multiplicity 0, so the kernels
// skip it; otherwise they test each instance exactly as brute force does.
#include <array>
#include <cstdint>
#include <optional>
#include <vector>

#include <glm/glm.hpp>

#include "sombra/topology/adjacency.hpp"

namespace sombra {

// The clusters' contents (what hssv uploads, and what the CPU search copies its planes from).
struct EdgeClusterLayout {
  static constexpr uint32_t kClusterSize = 64;  // hssv_clusters.comp.glsl's local size

  // Per slot, kClusterSize slots per cluster, its instance i as i << 2 | (o0 < 0) << 1 | (o1 < 0)
  // with o0, o1 the order signs of its two opposites where the cluster is bounded (0 elsewhere);
  // slots past a cluster's instances hold kNoInstance. Clusters [0, boundedClusters) have a
  // bound, the rest are always tested. (The adjacency's instances, 16 bytes each within
  // maxStorageBufferRange < 2^32, number fewer than 2^28.)
  static constexpr uint32_t kNoInstance = 0xFFFFFFFFu;
  std::vector<uint32_t> slots;
  // Per slot s of a bounded cluster, the planes of its instance's two opposite triangles as the
  // adjacency holds them, in its order: at 2 s and 2 s + 1 (zero in an empty slot).
  std::vector<glm::vec4> planes;
  // Per bounded cluster c the box of its q0 planes (minimum (a, b, c, d) at 4 c, maximum at
  // 4 c + 1), then of its q1 planes (4 c + 2, 4 c + 3).
  std::vector<glm::vec4> bounds;
  uint32_t boundedClusters = 0;

  uint32_t clusterCount() const { return uint32_t(slots.size() / kClusterSize); }
  static uint32_t instanceOf(uint32_t slot) { return slot >> 2; }
};

// The oriented planes q0, q1 of `instance` as the header says, or none where it is always tested.
std::optional<std::array<glm::vec4, 2>> orientedPlanes(const EdgeAdjacency& adjacency, uint32_t instance);

// The clusters of `adjacency`'s instances as the header says.
EdgeClusterLayout buildEdgeClusters(const EdgeAdjacency& adjacency);

}  // namespace sombra
