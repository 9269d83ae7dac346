#pragma once
// Method sm: one perspective shadow map (a spot light's, Sec. 2.4.3) from the light along
// options.shadowMap.spotDirection (default: towards the scene's centre) with a square frustum of
// options.shadowMap.spotFovDegrees; samples outside the frustum are lit. No culling.
#include <memory>

#include "shadow_method.hpp"

namespace sombra::gpu {

std::unique_ptr<ShadowMethod> createSmMethod(const MethodSetup& setup);

}  // namespace sombra::gpu
