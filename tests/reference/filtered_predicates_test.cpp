// The referee's filters (core/src/reference/filtered_sample.hpp) against CGAL's exact predicates
// where double arithmetic errs: lights within a rounding of a triangle's plane, far from the
// origin and near it, and coplanarity of triangles cut from one tilted plane. Every filtered sign
// must be the exact one, while the same polynomial evaluated in plain double gets some wrong (so
// the cases are hard enough to need the filter's bound).
#include <cstdint>
#include <random>
#include <vector>

#include <CGAL/Exact_predicates_exact_constructions_kernel.h>
#include <gtest/gtest.h>

#include "filtered_sample.hpp"
#include "rounding_modes.hpp"

namespace sombra {
namespace {

using K = CGAL::Exact_predicates_exact_constructions_kernel;

K::Point_3 point(const glm::vec3& v) { return {double(v.x), double(v.y), double(v.z)}; }

// The exact side of point light l (w = 1) relative to the plane of t, as lightSide() orients it.
int exactLightSide(const TriangleCorners& t, const glm::vec3& l) {
  return int(CGAL::orientation(point(t[0]), point(t[1]), point(t[2]), point(l)));
}

// lightSide() in plain double, as a filter without a bound would take it.
int naiveLightSide(const TriangleCorners& t, const glm::vec3& l) {
  const glm::dvec3 a(t[0]), n = glm::cross(glm::dvec3(t[1]) - a, glm::dvec3(t[2]) - a);
  const double v = glm::dot(n, glm::dvec3(l) - a);
  return (v > 0.0) - (v < 0.0);
}

// Triangles of the plane z = x + y (offset by `origin`), from float points exactly on it with full
// mantissas, and lights exactly on it or one ulp of z above or below it: exact signs of 0 and of
// the smallest values, whose double evaluation rounds products of 72 bits.
struct NearPlane {
  std::vector<TriangleCorners> triangles;
  std::vector<glm::vec3> points;
};

NearPlane nearPlane(const glm::vec3& origin, uint32_t seed) {
  std::mt19937 random(seed);
  std::uniform_int_distribution<uint32_t> mantissa(0, (1u << 22) - 1);
  // x, y in [1, 2) with the same last bit, so that x + y is a float.
  const auto on = [&]() {
    const uint32_t a = mantissa(random), b = mantissa(random);
    const float x = 1.0f + float(2 * a + (b & 1)) * 0x1p-23f, y = 1.0f + float(2 * b + (b & 1)) * 0x1p-23f;
    const glm::vec3 q(x, y, x + y);
    EXPECT_EQ(double(q.z), double(x) + double(y));
    return q + origin;
  };
  NearPlane p;
  for (int i = 0; i < 100; ++i) p.triangles.push_back({on(), on(), on()});
  for (int i = 0; i < 40; ++i) {
    const glm::vec3 q = on();
    p.points.push_back(q);
    p.points.push_back({q.x, q.y, std::nextafter(q.z, 1e30f)});
    p.points.push_back({q.x, q.y, std::nextafter(q.z, -1e30f)});
  }
  return p;
}

TEST(FilteredPredicates, LightSidesNextToAPlaneAreExact) {
  uint64_t naiveWrong = 0, zero = 0, checked = 0;
  for (const glm::vec3& origin : {glm::vec3(0.0f), glm::vec3(-2.0f, 4.0f, 8.0f)}) {
    const NearPlane p = nearPlane(origin, 7);
    const ScopedNearestRounding nearest;
    for (const TriangleCorners& t : p.triangles)
      for (const glm::vec3& l : p.points) {
        const int exact = exactLightSide(t, l);
        EXPECT_EQ(lightSideSign(t, glm::vec4(l, 1.0f), true), exact);
        EXPECT_EQ(lightSideSign(t, glm::vec4(l, 1.0f), false), exact);
        naiveWrong += naiveLightSide(t, l) != exact;
        zero += exact == 0;
        ++checked;
      }
  }
  std::printf("%llu light sides, %llu exactly 0, %llu wrong in plain double\n", (unsigned long long)checked,
              (unsigned long long)zero, (unsigned long long)naiveWrong);
  EXPECT_GT(naiveWrong, 100u);
}

TEST(FilteredPredicates, CoplanarityOfTriangles) {
  const NearPlane p = nearPlane(glm::vec3(0.0f), 11);
  const ScopedNearestRounding nearest;
  uint64_t coplanarPairs = 0;
  for (size_t i = 0; i + 1 < p.triangles.size(); i += 2) {
    const TriangleCorners& a = p.triangles[i];
    const TriangleCorners& b = p.triangles[i + 1];
    bool exact = true;
    for (const glm::vec3& u : b) exact = exact && CGAL::coplanar(point(a[0]), point(a[1]), point(a[2]), point(u));
    EXPECT_EQ(coplanar(a, b, true), exact);
    EXPECT_TRUE(coplanar(a, a, true));
    // A triangle with its own corners in another order lies in its plane, exactly.
    EXPECT_TRUE(coplanar(a, TriangleCorners{a[2], a[0], a[1]}, true));
    coplanarPairs += exact;
  }
  EXPECT_EQ(coplanarPairs, p.triangles.size() / 2);
  // One corner an ulp off the plane: not coplanar.
  const TriangleCorners& a = p.triangles[0];
  const TriangleCorners off = {p.triangles[1][0], p.triangles[1][1],
                               {p.triangles[1][2].x, p.triangles[1][2].y, std::nextafter(p.triangles[1][2].z, 1e30f)}};
  EXPECT_FALSE(coplanar(a, off, true));
}

}  // namespace
}  // namespace sombra
