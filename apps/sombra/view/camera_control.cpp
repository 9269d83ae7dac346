#include "camera_control.hpp"

#include <algorithm>
#include <cmath>

#include <glm/gtc/matrix_transform.hpp>

namespace sombra::cli::view {
namespace {

constexpr float kRadiansPerPixel = 0.005f;
constexpr float kZoomPerStep = 0.9f;
// Turning stops this close to straight up or down, where the up vector would flip.
constexpr float kMaxPitchCosine = 0.995f;

glm::vec3 rotate(const glm::vec3& v, float radians, const glm::vec3& axis) {
  return glm::vec3(glm::rotate(glm::mat4(1.0f), radians, axis) * glm::vec4(v, 0.0f));
}

}  // namespace

CameraControl::CameraControl(const Camera& start, const Bounds& sceneBounds)
    : camera_(start),
      centre_(sceneBounds.empty() ? start.position + start.direction : sceneBounds.center()),
      speed_(sceneBounds.empty() ? 1.0f : 0.5f * sceneBounds.diagonal()) {}

void CameraControl::update(const CameraInput& input) {
  if (mode_ == CameraMode::Orbit) {
    if (input.drag != glm::vec2(0.0f) || input.wheel != 0.0f) orbit(input.drag, input.wheel);
    return;
  }
  if (input.drag != glm::vec2(0.0f)) turn(input.drag);
  if (input.move != glm::vec3(0.0f)) {
    const glm::vec3 forward = glm::normalize(camera_.direction);
    const glm::vec3 right = glm::normalize(glm::cross(forward, camera_.up));
    const glm::vec3 up = glm::cross(right, forward);
    camera_.position += speed_ * input.seconds * (input.move.x * right + input.move.y * up + input.move.z * forward);
  }
}

void CameraControl::turn(const glm::vec2& drag) {
  const glm::vec3 up = glm::normalize(camera_.up);
  glm::vec3 forward = rotate(glm::normalize(camera_.direction), -drag.x * kRadiansPerPixel, up);
  const glm::vec3 right = glm::normalize(glm::cross(forward, up));
  const glm::vec3 pitched = rotate(forward, -drag.y * kRadiansPerPixel, right);
  if (std::abs(glm::dot(pitched, up)) < kMaxPitchCosine) forward = pitched;
  camera_.direction = forward;
}

void CameraControl::orbit(const glm::vec2& drag, float wheel) {
  const glm::vec3 up = glm::normalize(camera_.up);
  glm::vec3 offset = camera_.position - centre_;
  offset = rotate(offset, -drag.x * kRadiansPerPixel, up);
  const glm::vec3 right = glm::normalize(glm::cross(-offset, up));
  const glm::vec3 pitched = rotate(offset, -drag.y * kRadiansPerPixel, right);
  if (std::abs(glm::dot(glm::normalize(pitched), up)) < kMaxPitchCosine) offset = pitched;
  offset *= std::pow(kZoomPerStep, wheel);
  camera_.position = centre_ + offset;
  camera_.direction = glm::normalize(-offset);
}

}  // namespace sombra::cli::view
