// stack:N (procedural.hpp): N plates above one another, so that N shadow volumes overlap on the
// ground below them: more than a stencil's 255 from N = 256 on.
#include "procedural_layouts.hpp"
#include "scene_builder.hpp"
#include "staging.hpp"

namespace sombra {

Scene makeStack(uint32_t plates) {
  Scene scene;
  SceneBuilder builder(scene);
  builder.reserve(4 * uint64_t{plates}, 2 * uint64_t{plates});
  for (uint32_t i = 0; i < plates; ++i) {
    builder.beginMesh("plate", paletteColor(i));
    const double y = 1.0 + double(i) / plates;
    for (const auto& [x, z] : {std::pair{-1.0, -1.0}, {-1.0, 1.0}, {1.0, 1.0}, {1.0, -1.0}})
      builder.vertex(glm::dvec3(x, y, z));
    builder.quad(0, 1, 2, 3);
  }
  stageObjects(scene, 0.0f);
  // From the +x, +z side and above, so that the plates and the shadow under them are in view.
  scene.camera.position = glm::vec3(4.5f, 5.0f, 6.0f);
  scene.camera.direction = glm::vec3(0.0f, 0.8f, 0.0f) - scene.camera.position;
  scene.camera.up = glm::vec3(0.0f, 1.0f, 0.0f);
  scene.camera.fovYDegrees = 50.0f;
  return scene;
}

}  // namespace sombra
