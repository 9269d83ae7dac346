#include "sombra/reference/pinhole_rays.hpp"

#include <cmath>

namespace sombra {

PinholeRays::PinholeRays(const Camera& camera, uint32_t width, uint32_t height)
    : origin_(camera.position),
      forward_(glm::normalize(camera.direction)),
      right_(glm::normalize(glm::cross(forward_, camera.up))),
      up_(glm::cross(right_, forward_)) {
  halfHeight_ = std::tan(glm::radians(camera.fovYDegrees) * 0.5f);
  halfWidth_ = halfHeight_ * float(width) / float(height);
  pixelScale_ = 2.0f * halfHeight_ / float(height);
}

}  // namespace sombra
