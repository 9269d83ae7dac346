#pragma once
// Shading of a reference G-buffer with the scene's own materials and light.
#include <vector>

#include "sombra/image/image.hpp"
#include "sombra/reference/gbuffer.hpp"

namespace sombra {

// Base colour of every scene triangle: that of the mesh range holding it.
std::vector<glm::vec3> triangleBaseColors(const Scene& scene);

// shadeGBuffer with the scene's mesh colours and scene.light.
Image shadeScene(const Scene& scene, const GBuffer& gbuffer, const std::vector<uint8_t>& mask);
// shadeGBuffer with the scene's mesh colours and several lights, masks[i] that of lights[i].
Image shadeScene(const Scene& scene, const GBuffer& gbuffer, const std::vector<std::vector<uint8_t>>& masks,
                 const std::vector<glm::vec4>& lights);

}  // namespace sombra
