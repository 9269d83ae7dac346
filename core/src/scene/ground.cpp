#include "sombra/scene/ground.hpp"

#include <algorithm>

#include "staging.hpp"

namespace sombra {

void addGroundUnder(Scene& scene) {
  const Bounds bounds = scene.bounds();
  const glm::vec3 extent = bounds.extent();
  const float size = std::max({extent.x, extent.y, extent.z});
  const float groundY = bounds.min.y - 0.01f * size;
  if (scene.light.w != 0.0f && scene.light.y > bounds.max.y) {
    addGround(scene, groundY);
    return;
  }
  // The shadow of a light inside or below the scene, or of a directional one, has no bound on
  // the plane: a generous square around the footprint.
  const glm::dvec2 lo(bounds.min.x - size, bounds.min.z - size), hi(bounds.max.x + size, bounds.max.z + size);
  appendGroundQuad(scene, lo, hi, groundY);
}

}  // namespace sombra
