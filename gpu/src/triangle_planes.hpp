#pragma once
// Per scene triangle, topology's trianglePlane(): the planes facing() is decided on, the same as
// the stencil methods', so the shaders that read them drop a triangle holding the light exactly
// where those methods' volumes have none. Independent of the light.
#include "context.hpp"
#include "sombra/scene/scene.hpp"

namespace sombra::gpu {

// A device-local storage buffer of one vec4 per triangle of `scene`.
Buffer uploadTrianglePlanes(const Context& context, const Scene& scene);

}  // namespace sombra::gpu
