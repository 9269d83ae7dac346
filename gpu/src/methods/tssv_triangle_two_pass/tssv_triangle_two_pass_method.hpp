#pragma once
// The per-triangle tessellation method of Ch. 6.1 (Fig. 6.1), tssv-triangle-two-pass: every
// triangle with non-zero facing gets its own closed shadow volume, wound by its facing as the
// silhouette volume's caps and sides are. One patch per triangle is tessellated into its three
// sides and its dark cap (stage "sides"); the light caps are drawn by a geometry shader in a second
// pass (stage "caps", z-fail only). The volumes of a mesh sum to its silhouette volume: the side
// quads two triangles put on a shared edge are the same two triangles from bit-identical points,
// wound oppositely. The single-pass variant of Fig. 6.2 is not provided: laid out the same way
// (the light cap from corners with the cap bias added to their depth) it missed the reference
// on lavapipe at a few pixels where sides graze a surface, whatever the bias, and the count moved
// with the order in which the tessellator emits the same triangles, which no layout controls.
#include <memory>

#include "shadow_method.hpp"
#include "stencil/shadow_volume_pass.hpp"

namespace sombra::gpu {

// The pass must outlive the method. Uploads the reference-edge adjacency of `scene` (for its
// triangle planes and sorted corners) once. Counts with the pass's "camera_count" (z-pass) and
// ends with "mask". Throws "method tssv-triangle-two-pass needs tessellationShader" (checked
// first), "... needs geometryShader", "... needs depthClamp" when the device lacks them,
// std::invalid_argument for a light with w < 0.
std::unique_ptr<ShadowMethod> createTssvTriangleTwoPassMethod(const Context& context, const Scene& scene,
                                                              const GBufferPass& gbuffer, StencilCounting counting);

}  // namespace sombra::gpu
