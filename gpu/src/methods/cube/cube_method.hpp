#pragma once
// Method cube: an omnidirectional cube shadow map (Sec. 4.1), all six faces in one pass (a layer
// per emitted triangle from the geometry shader). options.shadowMap.cubeCulling picks the thesis' variants:
// "none" (Cube6), "objects" (Optim: meshes drawn only into the faces their bounding spheres reach)
// and "efc" (Optim + EFC: also only the faces whose frusta meet the view frustum). Culling never
// changes the mask: every volume it tests is widened by the normal offset and rounding slack.
#include <memory>

#include "shadow_method.hpp"

namespace sombra::gpu {

std::unique_ptr<ShadowMethod> createCubeMethod(const MethodSetup& setup);

}  // namespace sombra::gpu
