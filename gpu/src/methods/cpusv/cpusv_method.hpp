#pragma once
// Method cpusv (Ch. 5.3): silhouette and shadow-volume triangles computed on the CPU each frame,
// uploaded, and counted by the GPU (ShadowVolumePass: z-fail or z-pass, two-sided stencil, depth clamp).
#include <memory>
#include <string>

#include "shadow_method.hpp"
#include "stencil/shadow_volume_pass.hpp"

namespace sombra::gpu {

// The pass must outlive the method. `algorithm` and `kernel` name the CPU extraction
// (parseAlgorithm, parseKernel). Throws "method cpusv needs depthClamp" when the device lacks it,
// std::invalid_argument for a light with w < 0 or an algorithm without that kernel.
std::unique_ptr<ShadowMethod> createCpusvMethod(const Context& context, const Scene& scene, const GBufferPass& gbuffer,
                                                StencilCounting counting, const std::string& algorithm,
                                                const std::string& kernel);

}  // namespace sombra::gpu
