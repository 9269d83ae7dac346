#include "plane_classes.hpp"

#include <algorithm>
#include <cmath>
#include <unordered_map>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>

#include "filtered_sample.hpp"
#include "rounding_modes.hpp"

namespace sombra {
namespace {

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;

// A float plane quantized: equal keys only propose a class, coplanar() decides.
struct PlaneKey {
  int64_t n[3];
  int64_t offset;
  bool operator==(const PlaneKey& o) const {
    return n[0] == o.n[0] && n[1] == o.n[1] && n[2] == o.n[2] && offset == o.offset;
  }
};

struct PlaneKeyHash {
  size_t operator()(const PlaneKey& k) const {
    uint64_t h = 0xcbf29ce484222325ull;
    for (const int64_t v : {k.n[0], k.n[1], k.n[2], k.offset}) h = (h ^ uint64_t(v)) * 0x100000001b3ull;
    return size_t(h);
  }
};

}  // namespace

std::vector<uint32_t> planeClasses(const std::vector<glm::vec3>& positions, const std::vector<glm::uvec3>& triangles,
                                   bool staticFilter) {
  const ScopedNearestRounding nearest;
  std::vector<uint32_t> classes(triangles.size());
  double extent = 0.0;
  for (const glm::vec3& p : positions)
    extent = std::max({extent, std::abs(double(p.x)), std::abs(double(p.y)), std::abs(double(p.z))});
  const double offsetQuantum = std::max(extent, 1e-30) * 0x1p-20;
  std::unordered_map<PlaneKey, uint32_t, PlaneKeyHash> representatives;
  representatives.reserve(triangles.size());
  for (uint32_t t = 0; t < triangles.size(); ++t) {
    classes[t] = t;
    const TriangleCorners c = {positions[triangles[t].x], positions[triangles[t].y], positions[triangles[t].z]};
    const glm::dvec3 a(c[0]), n = glm::cross(glm::dvec3(c[1]) - a, glm::dvec3(c[2]) - a);
    const double length = glm::length(n);
    if (!(length > 0.0) || !std::isfinite(length)) continue;
    glm::dvec3 unit = n / length;
    const int largest = std::abs(unit.x) >= std::abs(unit.y) ? (std::abs(unit.x) >= std::abs(unit.z) ? 0 : 2)
                                                             : (std::abs(unit.y) >= std::abs(unit.z) ? 1 : 2);
    if (unit[largest] < 0.0) unit = -unit;
    const double offset = glm::dot(unit, a) / offsetQuantum;
    if (!(std::abs(offset) < 0x1p62)) continue;
    const PlaneKey key{{std::llround(unit.x * 0x1p16), std::llround(unit.y * 0x1p16), std::llround(unit.z * 0x1p16)},
                       std::llround(offset)};
    const auto [slot, inserted] = representatives.try_emplace(key, t);
    if (inserted) {
      // Only a triangle with an interior may represent a plane (a collinear one spans none).
      if (CGAL::collinear(Kernel::Point_3(c[0].x, c[0].y, c[0].z), Kernel::Point_3(c[1].x, c[1].y, c[1].z),
                          Kernel::Point_3(c[2].x, c[2].y, c[2].z)))
        representatives.erase(slot);
      continue;
    }
    const glm::uvec3& r = triangles[slot->second];
    if (coplanar({positions[r.x], positions[r.y], positions[r.z]}, c, staticFilter)) classes[t] = slot->second;
  }
  return classes;
}

}  // namespace sombra
