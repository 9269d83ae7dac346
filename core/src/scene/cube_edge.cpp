// cube-edge (procedural.hpp): thesis Fig. 5.2, the light exactly in the plane of a cube face.
#include "box.hpp"
#include "procedural_layouts.hpp"
#include "scene_builder.hpp"
#include "staging.hpp"

namespace sombra {

Scene makeCubeEdge() {
  Scene scene;
  SceneBuilder builder(scene);
  appendBox(builder, glm::dvec3(0.0), glm::dvec3(1.0), true, "cube", glm::vec3(0.85f, 0.33f, 0.25f));
  // Above the middle of the top edge x = 1, y = 1: in the plane x = 1 of the side face.
  scene.light = glm::vec4(1.0f, 4.0f, 0.0f, 1.0f);
  // Floating, so the shadow boundary that the side face casts (the line x = 1 on the ground) is
  // not hidden under the cube.
  addGround(scene, -1.5f);
  // From the +x, +z side: sees the side face x = 1, the lit ground beyond it and the shadow.
  scene.camera.position = glm::vec3(5.5f, 3.5f, 7.0f);
  scene.camera.direction = glm::vec3(-0.75f, -1.0f, 0.0f) - scene.camera.position;
  scene.camera.up = glm::vec3(0.0f, 1.0f, 0.0f);
  scene.camera.fovYDegrees = 50.0f;
  return scene;
}

}  // namespace sombra
