#pragma once
// The reference G-buffer: primary rays through pixel centres, traced exactly with Embree.
#include <cstdint>

#include "sombra/image/gbuffer.hpp"
#include "sombra/reference/embree_scene.hpp"
#include "sombra/scene/scene.hpp"

namespace sombra {

// `embree` must have been built from `scene`. Traces one ray per pixel centre of a width x height
// image (PinholeRays) in 4x4-pixel packets, in parallel. Each hit stores the position where the ray
// meets the plane of the triangle hit (samplePosition()), the scene triangle index, and the unit
// normal of that triangle's plane turned towards the camera (soups have arbitrary winding). Throws
// std::runtime_error on an Embree error.
GBuffer traceGBuffer(const EmbreeScene& embree, const Scene& scene, const Camera& camera, uint32_t width,
                     uint32_t height);

}  // namespace sombra
