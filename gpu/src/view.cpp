#include "view.hpp"

#include <cmath>

namespace sombra::gpu {

ViewConstants viewConstants(const Camera& camera, uint32_t width, uint32_t height, float near) {
  // The same basis and scales as PinholeRays.
  const glm::vec3 forward = glm::normalize(camera.direction);
  const glm::vec3 right = glm::normalize(glm::cross(forward, camera.up));
  const glm::vec3 up = glm::cross(right, forward);
  const float halfHeight = std::tan(glm::radians(camera.fovYDegrees) * 0.5f);
  const float halfWidth = halfHeight * float(width) / float(height);
  const float pixelScale = 2.0f * halfHeight / float(height);
  const glm::vec3& o = camera.position;

  // Rows of the matrix; Vulkan's NDC y points down, the image's up vector up.
  const glm::vec4 rowX(right / halfWidth, -glm::dot(right, o) / halfWidth);
  const glm::vec4 rowY(-up / halfHeight, glm::dot(up, o) / halfHeight);
  const glm::vec4 rowZ(0.0f, 0.0f, 0.0f, near);
  const glm::vec4 rowW(forward, -glm::dot(forward, o));
  ViewConstants v;
  v.viewProjection = glm::transpose(glm::mat4(rowX, rowY, rowZ, rowW));
  v.origin = glm::vec4(o, pixelScale);
  v.forward = glm::vec4(forward, halfWidth);
  v.right = glm::vec4(right, halfHeight);
  v.up = glm::vec4(up, near);
  return v;
}

}  // namespace sombra::gpu
