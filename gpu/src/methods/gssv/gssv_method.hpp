#pragma once
// Method gssv (Ch. 5.2, 6.6): the silhouette test and the extrusion of the sides in a geometry
// shader over the edge instances, the caps (z-fail) in a second geometry-shader draw over the
// triangles; nothing is written to memory between them and the stencil test.
#include <memory>

#include "shadow_method.hpp"
#include "stencil/shadow_volume_pass.hpp"

namespace sombra::gpu {

// Reads the scene's shared reference-edge adjacency buffers (at most 2 opposite vertices per
// instance). Stages: "sides", "caps" (z-fail), the pass's "camera_count" (z-pass) and "mask".
std::unique_ptr<ShadowMethod> createGssvMethod(const MethodSetup& setup);

}  // namespace sombra::gpu
