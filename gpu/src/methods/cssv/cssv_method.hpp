#pragma once
// Method cssv (Ch. 8.2): the silhouette extracted in a compute shader every frame as encoded edge
// copies (instance, sign of the multiplicity), drawn by SilhouetteVolume with the caps straight
// from the triangles, counted by ShadowVolumePass.
#include <memory>

#include "shadow_method.hpp"
#include "stencil/shadow_volume_pass.hpp"

namespace sombra::gpu {

std::unique_ptr<ShadowMethod> createCssvMethod(const MethodSetup& setup);

}  // namespace sombra::gpu
