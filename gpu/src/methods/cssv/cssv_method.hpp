#pragma once
// Method cssv (Ch. 8.2): silhouette extraction and shadow-volume geometry in compute shaders every
// frame, drawn indirectly by the same stencil path as cpusv (ShadowVolumePass).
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
