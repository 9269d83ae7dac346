#include "sombra/topology/precision.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace sombra {

CoordinatePrecision analyzePrecision(const Scene& scene) {
  CoordinatePrecision p;
  for (const glm::vec3& v : scene.positions)
    p.largestCoordinate = std::max({p.largestCoordinate, std::abs(v.x), std::abs(v.y), std::abs(v.z)});
  p.spacing = std::nextafter(p.largestCoordinate, std::numeric_limits<float>::infinity()) - p.largestCoordinate;
  double shortest = std::numeric_limits<double>::infinity();
  for (const glm::uvec3& t : scene.triangles)
    for (int k = 0; k < 3; ++k) {
      const double length = glm::length(glm::dvec3(scene.positions[t[k]]) - glm::dvec3(scene.positions[t[(k + 1) % 3]]));
      if (length > 0.0) shortest = std::min(shortest, length);
    }
  if (std::isfinite(shortest)) p.shortestEdge = float(shortest);
  p.stepsAcrossShortestEdge = p.largestCoordinate == 0.0f ? std::numeric_limits<double>::infinity()
                                                          : double(p.shortestEdge) / double(p.spacing);
  p.losesPrecision = p.shortestEdge > 0.0f && p.stepsAcrossShortestEdge < kPreciseSteps;
  return p;
}

}  // namespace sombra
