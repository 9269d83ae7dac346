// default (procedural.hpp): spheres, a non-manifold fin and an open box on a ground plane.
#include <cmath>
#include <numbers>

#include "box.hpp"
#include "procedural_layouts.hpp"
#include "scene_builder.hpp"
#include "staging.hpp"

namespace sombra {
namespace {

// Three quads around the vertical edge (x, 0.5..2.5, z): an edge with three triangles, as CAD
// models have where surfaces meet.
void appendFin(SceneBuilder& builder, const glm::dvec3& foot) {
  builder.beginMesh("fin", glm::vec3(0.35f, 0.70f, 0.40f));
  const glm::dvec3 up(0.0, 2.0, 0.0);
  builder.vertex(foot);
  builder.vertex(foot + up);
  for (uint32_t k = 0; k < 3; ++k) {
    const double angle = std::numbers::pi / 2 + 2.0 * std::numbers::pi * k / 3;
    const glm::dvec3 out = 1.5 * glm::dvec3(std::cos(angle), 0.0, std::sin(angle));
    builder.vertex(foot + out);
    builder.vertex(foot + out + up);
    builder.quad(0, 2 + 2 * k, 3 + 2 * k, 1);
  }
}

}  // namespace

Scene makeDefaultScene() {
  Scene scene;
  SceneBuilder builder(scene);
  appendSphereGrid(builder, scene, 3, 3, 32);
  appendFin(builder, glm::dvec3(7.0, 0.5, 0.0));
  appendBox(builder, glm::dvec3(-7.0, 1.25, 0.0), glm::dvec3(1.0), false, "open box", glm::vec3(0.30f, 0.55f, 0.85f));
  stageObjects(scene, 0.0f);
  return scene;
}

}  // namespace sombra
