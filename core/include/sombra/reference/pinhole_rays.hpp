#pragma once
// Primary rays of a pinhole camera: the view convention every renderer of sombra shares.
#include <cstdint>

#include <glm/glm.hpp>

#include "sombra/scene/scene.hpp"

namespace sombra {

class PinholeRays {
 public:
  // An image width x height (both > 0) with square pixels, vertical field of view
  // camera.fovYDegrees, camera.up pointing to the top row (row 0).
  PinholeRays(const Camera& camera, uint32_t width, uint32_t height);

  const glm::vec3& origin() const { return origin_; }
  // The unit view basis (forward, right, up: right-handed, up towards row 0), the image-plane size
  // of a pixel at unit distance, and the half extents of the image plane at unit distance.
  const glm::vec3& forward() const { return forward_; }
  const glm::vec3& right() const { return right_; }
  const glm::vec3& up() const { return up_; }
  float pixelScale() const { return pixelScale_; }
  float halfWidth() const { return halfWidth_; }
  float halfHeight() const { return halfHeight_; }

  // Direction through the image point (x, y), in pixels from the top-left image corner (pixel
  // (i, j) has its centre at (i + 0.5, j + 0.5)). Not normalized: its component along the unit
  // view direction is 1.
  glm::vec3 direction(float x, float y) const {
    return forward_ + (x * pixelScale_ - halfWidth_) * right_ + (halfHeight_ - y * pixelScale_) * up_;
  }

 private:
  glm::vec3 origin_, forward_, right_, up_;
  float pixelScale_, halfWidth_, halfHeight_;
};

// Where the ray origin + s direction (s > 0 not required) meets the plane of the triangle a b c,
// rounded to float: within sampleError() of the exact point on every axis. Computed in double
// where a bound on that computation's error shows it suffices, else with exact rationals. The
// ray must meet the plane in one point (direction not parallel to it, a b c not collinear);
// otherwise the result is not finite.
glm::vec3 samplePosition(const glm::vec3& origin, const glm::vec3& direction, const glm::vec3& a, const glm::vec3& b,
                         const glm::vec3& c);

// The bound samplePosition() keeps to: one ulp of the position's largest coordinate magnitude
// (at least the smallest normal float).
float sampleError(const glm::vec3& position);

}  // namespace sombra
