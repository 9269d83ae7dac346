#pragma once
// What the efficient frustum culling of method cube decides (thesis Sec. 4.1), for tests and
// reports that need to know which faces a view renders.
#include <cstdint>

#include <glm/glm.hpp>

#include "sombra/gpu/method_options.hpp"
#include "sombra/scene/scene.hpp"

namespace sombra::gpu {

// The faces (bit f: face f, looking along + (even f) or - (odd f) world axis f / 2) that cube with
// cubeCulling Frustum ("efc") renders for point light `light` (w != 0) when `camera` sees `scene` at
// width x height with options.size and options.normalOffset: those whose frustum meets the part
// of the view frustum where the scene's samples can be.
uint32_t efcCubeFaces(const Scene& scene, const Camera& camera, uint32_t width, uint32_t height,
                      const glm::vec4& light, const ShadowMapOptions& options);

}  // namespace sombra::gpu
