// TriangleTree against one-triangle trees scanned linearly (the traversal skips nothing), against
// densely sampled distances, and on edges at known distances from a segment and a ray.
#include "sombra/scene/triangle_tree.hpp"

#include <cmath>
#include <limits>
#include <random>

#include <gtest/gtest.h>

namespace sombra {
namespace {

Scene randomTriangles(uint32_t count, uint32_t seed, float spread) {
  std::mt19937 random(seed);
  std::uniform_real_distribution<float> coordinate(-spread, spread), offset(-1.0f, 1.0f);
  Scene scene;
  for (uint32_t i = 0; i < count; ++i) {
    const glm::vec3 center(coordinate(random), coordinate(random), coordinate(random));
    const auto first = uint32_t(scene.positions.size());
    for (int k = 0; k < 3; ++k) scene.positions.push_back(center + glm::vec3(offset(random), offset(random), offset(random)));
    scene.triangles.push_back({first, first + 1, first + 2});
  }
  // A degenerate triangle (a segment) and a point-like one.
  const auto first = uint32_t(scene.positions.size());
  scene.positions.insert(scene.positions.end(), {{0, 0, 0}, {1, 1, 1}, {2, 2, 2}, {5, 5, 5}});
  scene.triangles.push_back({first, first + 1, first + 2});
  scene.triangles.push_back({first + 3, first + 3, first + 3});
  scene.meshes.push_back({"soup", 0, uint32_t(scene.triangles.size()), glm::vec3(0.8f)});
  return scene;
}

Scene oneTriangle(const Scene& scene, uint32_t t) {
  Scene one;
  for (int k = 0; k < 3; ++k) one.positions.push_back(scene.positions[scene.triangles[t][k]]);
  one.triangles.push_back({0, 1, 2});
  return one;
}

TEST(TriangleTree, NearestDistanceIsTheLinearScansMinimum) {
  const Scene scene = randomTriangles(300, 7, 20.0f);
  const TriangleTree tree(scene);
  std::vector<TriangleTree> singles;
  for (uint32_t t = 0; t < scene.triangles.size(); ++t) singles.emplace_back(oneTriangle(scene, t));
  std::mt19937 random(11);
  std::uniform_real_distribution<double> coordinate(-25.0, 25.0);
  for (int q = 0; q < 200; ++q) {
    const glm::dvec3 p(coordinate(random), coordinate(random), coordinate(random));
    double linear = std::numeric_limits<double>::infinity();
    for (const TriangleTree& single : singles) linear = std::min(linear, single.nearestDistance(p));
    EXPECT_EQ(tree.nearestDistance(p), linear);
  }
}

TEST(TriangleTree, NearestDistanceBoundsTheSampledDistance) {
  const Scene scene = randomTriangles(40, 3, 4.0f);
  std::mt19937 random(5);
  std::uniform_real_distribution<double> coordinate(-6.0, 6.0);
  constexpr int kSteps = 200;
  for (uint32_t t = 0; t + 2 < scene.triangles.size(); ++t) {
    const TriangleTree single(oneTriangle(scene, t));
    const glm::dvec3 a(scene.positions[scene.triangles[t][0]]), b(scene.positions[scene.triangles[t][1]]),
        c(scene.positions[scene.triangles[t][2]]);
    const double longest = std::max({glm::length(b - a), glm::length(c - b), glm::length(a - c)});
    for (int q = 0; q < 5; ++q) {
      const glm::dvec3 p(coordinate(random), coordinate(random), coordinate(random));
      double sampled = std::numeric_limits<double>::infinity();
      for (int i = 0; i <= kSteps; ++i)
        for (int j = 0; i + j <= kSteps; ++j) {
          const double u = double(i) / kSteps, v = double(j) / kSteps;
          sampled = std::min(sampled, glm::length(p - (a + u * (b - a) + v * (c - a))));
        }
      const double bound = single.nearestDistance(p);
      EXPECT_LE(bound, sampled);
      EXPECT_GE(bound, sampled - longest / kSteps);
    }
  }
}

TEST(TriangleTree, NoTrianglesIsInfinitelyFarAndNeverNear) {
  const TriangleTree tree{Scene{}};
  EXPECT_EQ(tree.nearestDistance(glm::dvec3(0.0)), std::numeric_limits<double>::infinity());
  EXPECT_FALSE(tree.edgeNear(glm::dvec3(0.0), glm::dvec4(1, 0, 0, 1), 1.0));
}

TEST(TriangleTree, PointOnATriangleIsAtDistanceZero) {
  Scene scene;
  scene.positions = {{0, 0, 0}, {4, 0, 0}, {0, 0, 4}};
  scene.triangles = {{0, 1, 2}};
  const TriangleTree tree(scene);
  EXPECT_EQ(tree.nearestDistance({1.0, 0.0, 1.0}), 0.0);
  EXPECT_EQ(tree.nearestDistance({4.0, 0.0, 0.0}), 0.0);
  EXPECT_NEAR(tree.nearestDistance({1.0, 3.0, 1.0}), 3.0, 1e-8);
  EXPECT_NEAR(tree.nearestDistance({-3.0, 0.0, -4.0}), 5.0, 1e-8);
}

// An edge parallel to the x axis at distance d from the segment (or ray) along it. Below the
// distance by more than the allowances (1e-9 relatively, 1e-12 of the coordinates, here up to 20)
// the answer is false.
TEST(TriangleTree, EdgeNearHoldsExactlyUpToTheRadius) {
  const auto below = [](double r) { return r * (1.0 - 1e-6) - 1e-10; };
  for (const double d : {1e-6, 1e-3, 0.5}) {
    Scene scene;
    scene.positions = {{2, float(d), 0}, {3, float(d), 0}, {2.5f, 5, 0}};
    scene.triangles = {{0, 1, 2}};
    const TriangleTree tree(scene);
    const double exact = double(float(d));
    const glm::dvec3 from(0.0);
    for (const glm::dvec4 to : {glm::dvec4(10, 0, 0, 1), glm::dvec4(20, 0, 0, 2), glm::dvec4(1, 0, 0, 0)}) {
      EXPECT_TRUE(tree.edgeNear(from, to, exact)) << d;
      EXPECT_FALSE(tree.edgeNear(from, to, below(exact))) << d;
    }
    // The segment ends before the edge: its distance is from its end point.
    const double end = std::sqrt(1.0 + exact * exact);
    EXPECT_TRUE(tree.edgeNear(from, glm::dvec4(1, 0, 0, 1), end));
    EXPECT_FALSE(tree.edgeNear(from, glm::dvec4(1, 0, 0, 1), below(end)));
    // Pointing away, a ray never comes nearer than its origin's distance.
    EXPECT_FALSE(tree.edgeNear(from, glm::dvec4(-1, 0, 0, 0), 1.5));
  }
}

TEST(TriangleTree, EdgeNearIsTheLinearScansAnswer) {
  const Scene scene = randomTriangles(300, 9, 20.0f);
  const TriangleTree tree(scene);
  std::vector<TriangleTree> singles;
  for (uint32_t t = 0; t < scene.triangles.size(); ++t) singles.emplace_back(oneTriangle(scene, t));
  std::mt19937 random(13);
  std::uniform_real_distribution<double> coordinate(-25.0, 25.0), radius(0.01, 1.0);
  int near = 0;
  for (int q = 0; q < 300; ++q) {
    const glm::dvec3 from(coordinate(random), coordinate(random), coordinate(random));
    const glm::dvec4 to(coordinate(random), coordinate(random), coordinate(random), q % 3 == 0 ? 0.0 : 1.0);
    const double r = radius(random);
    bool linear = false;
    for (const TriangleTree& single : singles) linear = linear || single.edgeNear(from, to, r);
    EXPECT_EQ(tree.edgeNear(from, to, r), linear);
    near += linear;
  }
  EXPECT_GT(near, 30);
  EXPECT_LT(near, 270);
}

}  // namespace
}  // namespace sombra
