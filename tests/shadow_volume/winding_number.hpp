#pragma once
// Generalized winding number of shadow-volume triangles around a point: the sum of their signed
// solid angles over 4 pi (Van Oosterom-Strackee, double). Corners at infinity (w = 0) are seen
// in their direction. Positive inside a surface whose normals point out of it.
#include <cmath>

#include <glm/glm.hpp>

#include "sombra/shadow_volume/geometry.hpp"

namespace sombra::test {

inline glm::dvec3 directionFrom(const glm::dvec3& p, const glm::vec4& corner) {
  if (corner.w == 0.0f) return glm::normalize(glm::dvec3(corner));
  return glm::normalize(glm::dvec3(corner) / double(corner.w) - p);
}

inline double solidAngle(const glm::dvec3& p, const HomogeneousTriangle& t) {
  const glm::dvec3 a = directionFrom(p, t[0]), b = directionFrom(p, t[1]), c = directionFrom(p, t[2]);
  const double numerator = glm::dot(a, glm::cross(b, c));
  const double denominator = 1.0 + glm::dot(a, b) + glm::dot(b, c) + glm::dot(c, a);
  return 2.0 * std::atan2(numerator, denominator);
}

inline double windingNumber(const glm::dvec3& p, const ShadowVolumeGeometry& volume) {
  double sum = 0.0;
  for (const auto* part : {&volume.sides, &volume.lightCaps, &volume.darkCaps})
    for (const HomogeneousTriangle& t : *part) sum += solidAngle(p, t);
  return sum / (4.0 * std::acos(-1.0));
}

}  // namespace sombra::test
