#pragma once
// Method gssv (Ch. 5.2, 6.6): the silhouette test and the extrusion of the sides in a geometry
// shader over the edge instances, the caps (z-fail) in a second geometry-shader draw over the
// triangles; nothing is written to memory between them and the stencil test.
#include <memory>

#include "shadow_method.hpp"
#include "stencil/shadow_volume_pass.hpp"

namespace sombra::gpu {

// The pass must outlive the method. Uploads the reference-edge adjacency of `scene` (at most 2
// opposite vertices per instance) once. Stages: "sides", "caps" (z-fail), the pass's
// "camera_count" (z-pass) and "mask". Throws "method gssv needs geometryShader" or "... needs
// depthClamp" when the device lacks them, std::invalid_argument for a light with w < 0.
std::unique_ptr<ShadowMethod> createGssvMethod(const Context& context, const Scene& scene, const GBufferPass& gbuffer,
                                               StencilCounting counting);

}  // namespace sombra::gpu
