#include "sombra/reference/light_facing.hpp"

#include <stdexcept>

#include <fmt/core.h>

namespace sombra {

std::vector<uint8_t> facingLightMask(const Scene& scene, const GBuffer& gbuffer, const glm::vec4& light,
                                     const glm::vec3& camera) {
  std::vector<uint8_t> facing(gbuffer.triangle.size(), 0);
  const glm::dvec4 l(light);
  for (size_t i = 0; i < facing.size(); ++i) {
    const uint32_t triangle = gbuffer.triangle[i];
    if (triangle == GBuffer::kNoHit) continue;
    if (triangle >= scene.triangles.size())
      throw std::invalid_argument(fmt::format("facingLightMask: triangle {} of {}", triangle, scene.triangles.size()));
    const glm::uvec3& t = scene.triangles[triangle];
    const glm::dvec3 a(scene.positions[t[0]]);
    const glm::dvec3 n = glm::cross(glm::dvec3(scene.positions[t[1]]) - a, glm::dvec3(scene.positions[t[2]]) - a);
    const double towardsLight = glm::dot(n, glm::dvec3(l) - a * l.w);
    const double towardsCamera = glm::dot(n, glm::dvec3(camera) - a);
    facing[i] = towardsLight * towardsCamera > 0.0 ? 1 : 0;
  }
  return facing;
}

}  // namespace sombra
