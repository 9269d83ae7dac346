#pragma once
// Method tssv (Ch. 6.2): the silhouette test in a tessellation control shader over edge patches
// (reference edge, tessellation factors of Alg. 7), the |m| side quads bent out of the tessellated
// quad by the evaluation shader (Alg. 11), the caps (z-fail) drawn by a geometry shader.
#include <memory>

#include "shadow_method.hpp"
#include "stencil/shadow_volume_pass.hpp"

namespace sombra::gpu {

// Uploads the scene's shared reference-edge adjacency once more as edge
// patches of at most maxPatchOpposites(maxTessellationGenerationLevel) opposite vertices. Stages:
// "sides", "caps" (z-fail), the pass's "camera_count" (z-pass) and "mask".
std::unique_ptr<ShadowMethod> createTssvMethod(const MethodSetup& setup);

}  // namespace sombra::gpu
