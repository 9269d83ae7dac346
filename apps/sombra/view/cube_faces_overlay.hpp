#pragma once
// For cube: which face of the cube shadow map each surface sample looks up (its major axis from
// the light, as the lookup shader decides), tinted in that face's colour, and which faces the
// method draws (all six, or those its efc culling keeps).
#include <cstdint>
#include <optional>

#include "sombra/gpu/renderer.hpp"
#include "sombra/image/gbuffer.hpp"
#include "sombra/image/image.hpp"

namespace sombra::cli::view {

// The cube face (bit index of efcCubeFaces: 2 * axis, + 1 for the negative direction) holding
// direction `d` from the light.
uint32_t cubeFace(const glm::vec3& d);
// "+x", "-x", "+y", ...
const char* cubeFaceName(uint32_t face);

// Blends every surface pixel halfway to its face's colour; `light` is a point light (w != 0).
void drawCubeFaces(Image& image, const GBuffer& gbuffer, const glm::vec4& light);

// The faces (bits) that cube with `options` renders for this view and light: all with culling
// "none", efcCubeFaces() with "efc"; nothing with "objects", which decides per object on the GPU.
std::optional<uint32_t> drawnCubeFaces(const Scene& scene, const Camera& camera, uint32_t width, uint32_t height,
                        const glm::vec4& light, const gpu::MethodOptions& options);

}  // namespace sombra::cli::view
