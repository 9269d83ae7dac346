// box (procedural.hpp): a closed box standing on the ground, for lights placed on the geometry.
#include "box.hpp"
#include "procedural_layouts.hpp"
#include "scene_builder.hpp"
#include "staging.hpp"

namespace sombra {

Scene makeBoxOnGround() {
  Scene scene;
  SceneBuilder builder(scene);
  appendBox(builder, glm::dvec3(0.0, 1.0, 0.0), glm::dvec3(1.0), true, "box", glm::vec3(0.30f, 0.55f, 0.85f));
  stageObjects(scene, 0.0f);
  // From the +x, +z side, a little farther than the default framing, which cuts off a top corner.
  scene.camera.position = glm::vec3(5.0f, 4.5f, 6.5f);
  scene.camera.direction = glm::vec3(0.0f, 0.6f, 0.0f) - scene.camera.position;
  scene.camera.up = glm::vec3(0.0f, 1.0f, 0.0f);
  scene.camera.fovYDegrees = 50.0f;
  return scene;
}

}  // namespace sombra
