#pragma once
// The UV sphere of procedural.hpp: computed once per segment count, then placed many times.
#include <cstdint>
#include <glm/glm.hpp>
#include <string>
#include <vector>

#include "scene_builder.hpp"

namespace sombra {

struct UnitSphere {
  std::vector<glm::dvec3> vertices;   // top pole, rings top to bottom, bottom pole
  std::vector<glm::uvec3> triangles;  // outward winding (counter-clockwise seen from outside)
};

// segments must be even and >= 4. Returns segments * (segments - 2) triangles.
UnitSphere makeUnitSphere(uint32_t segments);

// Adds one mesh: the unit sphere scaled by `radius` and moved to `center`.
void appendSphere(SceneBuilder& builder, const UnitSphere& sphere, const glm::dvec3& center, double radius,
                  std::string name, const glm::vec3& baseColor);

}  // namespace sombra
