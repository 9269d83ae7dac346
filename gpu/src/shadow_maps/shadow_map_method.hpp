#pragma once
// What sm, cube and dpsm share (thesis Sec. 2.4.3, Ch. 4): per light, a depth-only layered render
// of the scene into the map's layers in one pass, then a compute pass that looks every G-buffer
// sample up in the map and writes the mask. Not precise: the mask is scored against the exact one
// (coverage_score.hpp), not compared pixel by pixel.
//
// Options (MethodOptions::shadowMap): size, a power of two in [256, 8192] that the device's image,
// framebuffer and layer limits allow, else OptionError(SmSize); depth format d32 or d16;
// constant and slope-scaled depth bias (the rasterizer's, pushing the map's depths away from the
// light); normal offset in texel footprints (the sample moves along its normal by that many
// texels' width at its distance before the lookup). The defaults (1, 2, 1) show no acne on the
// default scene at every size with either format (a D16 unit is 2^-16 of the whole depth range,
// most of which the reversed depth spends near the light: larger constant biases lose shadows). A directional light gets one orthographic layer over the scene's
// bounding sphere (layer 0 of the map, no culling) in every method.
#include <memory>

#include "shadow_maps/shadow_map_layers.hpp"
#include "shadow_method.hpp"

namespace sombra::gpu {

std::unique_ptr<ShadowMethod> createShadowMapMethod(const MethodSetup& setup, ShadowMapKind kind,
                                                    ShadowMapCulling culling);

// `size` texels per side, checked as above against `context`'s limits.
uint32_t checkedShadowMapSize(const Context& context, uint32_t size, ShadowMapKind kind);

}  // namespace sombra::gpu
