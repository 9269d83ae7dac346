#pragma once
// The per-triangle tessellation methods of Ch. 6.1: every triangle with non-zero facing gets its
// own closed shadow volume, wound by its facing as the silhouette volume's caps and sides are
// (the volumes of a mesh sum to its silhouette volume, so the masks are those of cssv).
//   tssv-triangle-two-pass (Fig. 6.1): a triangle patch tessellated into the three sides and the
//     dark cap (stage "sides"), the light caps drawn by a geometry shader in a second pass (stage
//     "caps", z-fail only).
//   tssv-triangle (Fig. 6.2): one quad patch per triangle tessellated into the whole volume
//     (stage "volumes"); its light cap fragments are given depth 0 instead of the cap bias.
#include <memory>

#include "shadow_method.hpp"
#include "stencil/shadow_volume_pass.hpp"

namespace sombra::gpu {

// The pass must outlive the method. Uploads the reference-edge adjacency of `scene` (for its
// triangle planes and sorted corners) once. Both count with the pass's "camera_count" (z-pass) and
// end with "mask". Throw "method <name> needs tessellationShader" (checked first), for the two-pass
// method "... needs geometryShader", "... needs depthClamp" when the device lacks them,
// std::invalid_argument for a light with w < 0.
std::unique_ptr<ShadowMethod> createTssvTriangleMethod(const Context& context, const Scene& scene,
                                                       const GBufferPass& gbuffer, StencilCounting counting);
std::unique_ptr<ShadowMethod> createTssvTriangleTwoPassMethod(const Context& context, const Scene& scene,
                                                              const GBufferPass& gbuffer, StencilCounting counting);

}  // namespace sombra::gpu
