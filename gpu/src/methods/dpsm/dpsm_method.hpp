#pragma once
// Method dpsm: dual-paraboloid shadow maps (Sec. 4.2, Listing 4.1's projection), both paraboloids
// in one pass, clipped against their hemispheres in the fragment stage. Paraboloid 0 looks down
// (-y), paraboloid 1 up: the seam is the horizontal plane through the light. Triangles are
// rasterized linearly between their projected corners, so large triangles are misplaced in the
// map (the thesis' interpolation artifacts), most near the seam. options.shadowMap.paraboloidCulling
// picks "none" (DP), "objects" (Optim) or "pc" (Optim + PC: only the paraboloids whose hemisphere the
// view frustum reaches); culling never changes the mask.
#include <memory>

#include "shadow_method.hpp"

namespace sombra::gpu {

std::unique_ptr<ShadowMethod> createDpsmMethod(const MethodSetup& setup);

}  // namespace sombra::gpu
