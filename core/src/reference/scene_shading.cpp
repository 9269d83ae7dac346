#include "sombra/reference/scene_shading.hpp"

#include "sombra/image/shading.hpp"

namespace sombra {

std::vector<glm::vec3> triangleBaseColors(const Scene& scene) {
  std::vector<glm::vec3> colors(scene.triangles.size(), glm::vec3(0.8f));
  for (const MeshRange& mesh : scene.meshes)
    for (uint32_t t = mesh.firstTriangle; t < mesh.firstTriangle + mesh.triangleCount && t < colors.size(); ++t)
      colors[t] = mesh.baseColor;
  return colors;
}

Image shadeScene(const Scene& scene, const GBuffer& gbuffer, const std::vector<uint8_t>& mask) {
  return shadeGBuffer(gbuffer, mask, triangleBaseColors(scene), scene.light);
}

Image shadeScene(const Scene& scene, const GBuffer& gbuffer, const std::vector<std::vector<uint8_t>>& masks,
                 const std::vector<glm::vec4>& lights) {
  return shadeGBuffer(gbuffer, masks, triangleBaseColors(scene), lights);
}

}  // namespace sombra
