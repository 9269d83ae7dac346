#pragma once
// Method cssv (Ch. 8.2): the silhouette extracted in a compute shader every frame as encoded edge
// copies (instance, sign of the multiplicity), drawn by SilhouetteVolume with the caps straight
// from the triangles, counted by ShadowVolumePass.
#include <memory>

#include "shadow_method.hpp"
#include "stencil/shadow_volume_pass.hpp"

namespace sombra::gpu {

// The pass must outlive the method. Uploads the reference-edge adjacency of `scene` once. Throws
// "method cssv needs depthClamp" when the device lacks it, std::invalid_argument for a light with
// w < 0.
std::unique_ptr<ShadowMethod> createCssvMethod(const Context& context, const Scene& scene, const GBufferPass& gbuffer,
                                               StencilCounting counting);

}  // namespace sombra::gpu
