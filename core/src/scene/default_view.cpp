#include "sombra/scene/default_view.hpp"

namespace sombra {
namespace {

float viewScale(const Bounds& bounds) {
  const float diag = bounds.diagonal();
  return diag > 0.0f ? diag : 1.0f;
}

}  // namespace

glm::vec4 defaultLight(const Bounds& bounds) {
  const glm::vec3 e = bounds.extent();
  const glm::vec3 offset(0.2f * e.x, 0.6f * e.y + 0.05f * viewScale(bounds), 0.3f * e.z);
  return glm::vec4(bounds.center() + offset, 1.0f);
}

Camera defaultCamera(const Bounds& bounds) {
  Camera camera;
  const glm::vec3 center = bounds.center();
  camera.position = center + glm::normalize(glm::vec3(-0.6f, 0.5f, 1.0f)) * (1.1f * viewScale(bounds));
  camera.direction = center - camera.position;
  camera.up = glm::vec3(0.0f, 1.0f, 0.0f);
  camera.fovYDegrees = 50.0f;
  return camera;
}

void setDefaultView(Scene& scene) {
  const Bounds bounds = scene.bounds();
  scene.light = defaultLight(bounds);
  scene.camera = defaultCamera(bounds);
}

}  // namespace sombra
