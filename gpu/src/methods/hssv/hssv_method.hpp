#pragma once
// Method hssv (Ch. 7, Sec. 7.7.2): octree-accelerated silhouette extraction on the GPU. The HSSV
// octree (depth 4, scale 1, bitmask8) is built on the CPU at creation and uploaded with its
// delta-coded IDs as nibble varints, or with IDs expanded to uint32 (options.hssv.ids,
// --hssv-ids; the same mask: HssvOctreeBuffers). Each frame a first kernel writes the edge ranges of the groups on the
// light's path from its lowest voxel to the root, and a second one decodes their IDs, outputs the
// SE IDs with their multiplicity and tests the PE IDs at the light, appending the encoded side
// copies with subgroup-aggregated atomics. Sides, caps and the stencil path are cssv's (SilhouetteVolume), so
// the volumes hold the same triangles as cssv's (in another order) and the masks are equal.
//
// Fallback: for a light the octree does not cover (a point light outside the root box, a
// directional light) the silhouette is cssv's brute-force kernel over all edge instances. The
// light comes per frame and so does the choice; the octree (the scene's shared one) is built at
// creation.
#include <memory>

#include "shadow_method.hpp"
#include "stencil/shadow_volume_pass.hpp"

namespace sombra::gpu {

std::unique_ptr<ShadowMethod> createHssvMethod(const MethodSetup& setup);

}  // namespace sombra::gpu
