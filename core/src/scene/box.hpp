#pragma once
// Axis-aligned boxes for the cube-edge and default scenes.
#include <glm/glm.hpp>
#include <string>

#include "scene_builder.hpp"

namespace sombra {

// Adds one mesh: the box center +- halfSize with 8 shared corners and faces wound outwards,
// 12 triangles, or 10 without the top (+y) face, leaving a hole.
void appendBox(SceneBuilder& builder, const glm::dvec3& center, const glm::dvec3& halfSize, bool withTop,
               std::string name, const glm::vec3& baseColor);

}  // namespace sombra
