#pragma once
// Method cpusv (Ch. 5.3): silhouette and shadow-volume triangles computed on the CPU each frame,
// uploaded, and counted by the GPU (ShadowVolumePass: z-fail or z-pass, two-sided stencil, depth clamp).
#include <memory>
#include <string>

#include "shadow_method.hpp"
#include "stencil/shadow_volume_pass.hpp"

namespace sombra::gpu {

// setup.options.cpusv picks the CPU extraction's algorithm and kernel; throws
// std::invalid_argument for an algorithm without that kernel. The adjacency is the scene's shared
// one; the silhouette of each light is extracted in prepare().
std::unique_ptr<ShadowMethod> createCpusvMethod(const MethodSetup& setup);

}  // namespace sombra::gpu
