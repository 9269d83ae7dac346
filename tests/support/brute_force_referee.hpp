#pragma once
// The referee's definition (docs/EXACTNESS.md) checked another way: CGAL's exact constructions
// (Epeck) build the sample point, the light and each crossing point as exact rationals, and
// every triangle of the scene is tried. Independent of the referee's homogeneous predicates, its
// filters and its candidate search; slow, so tests use it on a few hundred samples.
#include <cstdint>
#include <optional>

#include <CGAL/Exact_predicates_exact_constructions_kernel.h>
#include <CGAL/intersections.h>
#include <glm/glm.hpp>

#include "sombra/scene/scene.hpp"

namespace sombra::test {

struct BruteForceVerdict {
  bool defined = false;  // the ray meets the triangle's plane in one point
  bool lit = true;
  bool compared = false;
};

namespace brute_force {

using K = CGAL::Exact_predicates_exact_constructions_kernel;

inline K::Point_3 point(const glm::vec3& v) { return {double(v.x), double(v.y), double(v.z)}; }
inline K::Vector_3 vector(const glm::vec3& v) { return {double(v.x), double(v.y), double(v.z)}; }

// Where `line` meets `plane` in exactly one point.
inline std::optional<K::Point_3> meet(const K::Line_3& line, const K::Plane_3& plane) {
  const auto x = CGAL::intersection(line, plane);
  if (!x) return std::nullopt;
  if (const K::Point_3* p = boost::get<K::Point_3>(&*x)) return *p;
  return std::nullopt;
}

}  // namespace brute_force

// The verdict of the sample where the ray camera + t direction meets the plane of `triangle`.
inline BruteForceVerdict bruteForceVerdict(const Scene& scene, const glm::vec3& camera, const glm::vec3& direction,
                                           uint32_t triangle, const glm::vec4& light) {
  using namespace brute_force;
  BruteForceVerdict v;
  const auto corner = [&](uint32_t t, int k) { return point(scene.positions[scene.triangles[t][k]]); };
  const auto collinear = [&](uint32_t t) { return CGAL::collinear(corner(t, 0), corner(t, 1), corner(t, 2)); };
  if (collinear(triangle)) return v;
  const K::Plane_3 own(corner(triangle, 0), corner(triangle, 1), corner(triangle, 2));
  const auto p = meet(K::Line_3(point(camera), vector(direction)), own);
  if (!p) return v;
  v.defined = true;
  const bool directional = light.w == 0.0f;
  const K::Vector_3 towards = vector(glm::vec3(light));
  const K::Point_3 l = directional ? K::Point_3(CGAL::ORIGIN) : CGAL::ORIGIN + towards / K::FT(double(light.w));
  // The side of `plane` the light is on.
  const auto lightSide = [&](const K::Plane_3& plane) {
    return directional ? CGAL::sign(plane.orthogonal_vector() * towards) : CGAL::Sign(plane.oriented_side(l));
  };
  const CGAL::Sign cameraSide = CGAL::Sign(own.oriented_side(point(camera)));
  v.compared = cameraSide != CGAL::ZERO && cameraSide == lightSide(own);
  const K::Line_3 toLight = directional ? K::Line_3(*p, towards) : K::Line_3(*p, l);
  for (uint32_t t = 0; t < scene.triangles.size(); ++t) {
    if (t == triangle || collinear(t)) continue;
    const K::Plane_3 plane(corner(t, 0), corner(t, 1), corner(t, 2));
    const CGAL::Sign sampleSide = CGAL::Sign(plane.oriented_side(*p)), side = lightSide(plane);
    if (sampleSide == CGAL::ZERO || side == CGAL::ZERO || sampleSide == side) continue;
    const auto x = meet(toLight, plane);
    if (x && K::Triangle_3(corner(t, 0), corner(t, 1), corner(t, 2)).has_on(*x)) {
      v.lit = false;
      break;
    }
  }
  return v;
}

}  // namespace sombra::test
