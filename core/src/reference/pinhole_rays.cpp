#include "sombra/reference/pinhole_rays.hpp"

#include <cmath>
#include <cstring>
#include <limits>

#include <CGAL/Gmpq.h>

#include "sample_position.hpp"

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

namespace {

// The exact point, each coordinate rounded to the nearest double and then to float: within one
// float ulp of the exact coordinate.
glm::vec3 exactSamplePosition(const glm::vec3& origin, const glm::vec3& direction, const glm::vec3& a,
                              const glm::vec3& b, const glm::vec3& c) {
  using Q = CGAL::Gmpq;
  const Q e1[3] = {Q(b.x) - Q(a.x), Q(b.y) - Q(a.y), Q(b.z) - Q(a.z)};
  const Q e2[3] = {Q(c.x) - Q(a.x), Q(c.y) - Q(a.y), Q(c.z) - Q(a.z)};
  const Q n[3] = {e1[1] * e2[2] - e1[2] * e2[1], e1[2] * e2[0] - e1[0] * e2[2], e1[0] * e2[1] - e1[1] * e2[0]};
  const Q along = n[0] * Q(direction.x) + n[1] * Q(direction.y) + n[2] * Q(direction.z);
  if (CGAL::sign(along) == CGAL::ZERO) return glm::vec3(std::numeric_limits<float>::quiet_NaN());
  const Q offset = n[0] * (Q(a.x) - Q(origin.x)) + n[1] * (Q(a.y) - Q(origin.y)) + n[2] * (Q(a.z) - Q(origin.z));
  const Q s = offset / along;
  glm::vec3 p;
  for (int k = 0; k < 3; ++k) p[k] = float(CGAL::to_double(Q(origin[k]) + s * Q(direction[k])));
  return p;
}

}  // namespace

glm::vec3 samplePosition(const glm::vec3& origin, const glm::vec3& direction, const glm::vec3& a, const glm::vec3& b,
                         const glm::vec3& c) {
  const SampleInDouble sample = sampleInDouble(origin, direction, a, b, c);
  if (sample.precise) return sample.position;
  return exactSamplePosition(origin, direction, a, b, c);
}

float sampleError(const glm::vec3& position) { return sampleUlp(position); }

}  // namespace sombra
