#pragma once
// The near plane of a frame: never in front of anything the camera can see.
#include <cstdint>

#include "scene_resources.hpp"
#include "sombra/scene/scene.hpp"

namespace sombra::gpu {

// The near plane's distance for `camera` (in the scene's local frame) and an image of width x
// height: 1e-4 of the scene's diagonal, or less where geometry is nearer: the nearest triangle's
// distance times the cosine of the frustum's corner angle (less 2^-10 of it), so that the whole
// near pyramid (eye and near rectangle) lies nearer than every triangle and no visible point is
// clipped. Throws InputError naming the camera where no near plane can show the view: it touches
// a triangle, or is so close to one that the depths of the farthest geometry underflow float.
float nearPlane(SceneResources& scene, const Camera& camera, uint32_t width, uint32_t height);

}  // namespace sombra::gpu
