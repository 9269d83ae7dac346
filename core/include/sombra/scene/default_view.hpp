#pragma once
// Light and camera for a scene that brings none (imported files), derived from its bounds only.
#include "sombra/scene/scene.hpp"

namespace sombra {

// Point light above the scene, off-centre so that shadows are not straight down:
// center + (0.2 dx, 0.6 dy + 0.05 diag, 0.3 dz, w = 1) where (dx, dy, dz) = bounds.extent().
glm::vec4 defaultLight(const Bounds& bounds);

// Camera outside the bounds looking at their center, fov 50 degrees, up +y:
// position = center + normalize(-0.6, 0.5, 1.0) * 1.1 * diag, direction = center - position.
Camera defaultCamera(const Bounds& bounds);

// In both, a bounds with zero diagonal (a single point) counts as diag = 1 so the view stays valid.

// Sets scene.light and scene.camera from scene.bounds(); the scene must have positions.
void setDefaultView(Scene& scene);

}  // namespace sombra
