#pragma once
// Method hssv (Ch. 7, Sec. 7.7.2): octree-accelerated silhouette extraction on the GPU. The HSSV
// octree (depth 4, scale 1, bitmask8) and its outside hierarchy (depth 2, outside_geometry.hpp) are
// built on the CPU the first time a light is in one of them, and uploaded with their IDs in
// blocks of offsets, or expanded to uint32 (options.hssv.ids, --hssv-ids; the same mask:
// HssvOctreeBuffers), in up to 4 buffers of at most maxStorageBufferRange each, beside the slot
// planes of every edge instance. Each frame a first kernel
// writes the edge ranges of the groups on the light's path from its lowest voxel (or cell of the
// outside hierarchy) to the root, a range per piece of at most 256 IDs (so that a group of 100k
// IDs is not one work group's), and a second one decodes their IDs, outputs the SE IDs with their
// multiplicity and tests the PE IDs at the light, appending the encoded side copies with
// subgroup-aggregated atomics. Sides, caps and the stencil path are cssv's (SilhouetteVolume), so
// the volumes hold the same triangles as cssv's (in another order) and the masks are equal.
//
// With --hssv-hierarchy clusters (and with auto, the default, for directional lights and point
// lights outside the octree's box) the
// silhouette comes instead from the edge clusters (hssv_edge_clusters.hpp), built on the CPU the
// first time a light takes them: a first kernel lists the clusters whose box of planes does not
// prove that they hold no silhouette edge (stage cluster_list, no edge_ranges), and a second one,
// dispatched indirectly over that list, tests their instances as cssv does.
//
// Fallback: for a light neither covers (beyond the outside hierarchy's magnitudes,
// outside_geometry.hpp) the silhouette is cssv's brute-force kernel over all edge instances. The
// light comes per frame and so does the choice.
#include <memory>

#include "shadow_method.hpp"
#include "stencil/shadow_volume_pass.hpp"

namespace sombra::gpu {

std::unique_ptr<ShadowMethod> createHssvMethod(const MethodSetup& setup);

}  // namespace sombra::gpu
