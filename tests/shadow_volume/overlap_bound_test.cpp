// volumeOverlapBound against the shadow volumes themselves: the winding number of the volume at any
// point (its stencil count) never exceeds the bound, the bound sees the overlap of stacked
// occluders, and it stays below 255 where volumes do not pile up, so the stencil path is kept there.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include <fmt/core.h>
#include <tbb/parallel_for.h>

#include "shadow_volume/winding_number.hpp"
#include "silhouette/test_support.hpp"
#include "sombra/shadow_volume/overlap_bound.hpp"
#include "sombra/silhouette/extractor.hpp"

namespace sombra {
namespace {

uint32_t boundOf(const Scene& scene, const glm::vec4& light) {
  return volumeOverlapBound(scene.positions, scene.triangles, light);
}

class OverlapBound : public testing::TestWithParam<const char*> {};

TEST_P(OverlapBound, HoldsTheWindingNumberAtRandomPoints) {
  const char* name = GetParam();
  if (!test::sceneAvailable(name)) GTEST_SKIP() << name << " not found";
  const test::LoadedScene s = test::loadWithAdjacency(name);
  Bounds bounds = s.scene.bounds();
  test::LightGenerator generator(s.adjacency, bounds, 31);
  std::vector<glm::vec4> lights = generator.mixed(1);
  lights.push_back(s.scene.light);
  std::mt19937 rng(7);
  std::vector<glm::dvec3> points(300);
  for (glm::dvec3& p : points)
    for (int c = 0; c < 3; ++c) p[c] = std::uniform_real_distribution<double>(bounds.min[c], bounds.max[c])(rng);

  SilhouetteExtractor extractor(s.adjacency);
  for (const glm::vec4& light : lights) {
    const ShadowVolumeGeometry volume = buildShadowVolume(s.adjacency, extractor.extract(light), light);
    std::vector<double> winding(points.size());
    tbb::parallel_for(size_t{0}, points.size(), [&](size_t i) { winding[i] = test::windingNumber(points[i], volume); });
    double deepest = 0.0;
    for (const double w : winding) deepest = std::max(deepest, std::abs(w));
    const uint32_t bound = boundOf(s.scene, light);
    fmt::print("{} light ({}, {}, {}, {}): deepest count {:.0f}, bound {}\n", name, light.x, light.y, light.z, light.w,
               deepest, bound);
    EXPECT_LE(deepest, bound + 0.5) << "light " << light.x << " " << light.y << " " << light.z << " " << light.w;
  }
}

INSTANTIATE_TEST_SUITE_P(Scenes, OverlapBound,
                         testing::Values("cube-edge", "box", "spheres:2x2:segments=12", "hairball:20", "stack:40",
                                         "default"),
                         [](const auto& info) { return test::testNameOf(info.param); });

TEST(OverlapBound, SeesStackedOccluders) {
  // Below the middle of the stack every plate's frustum holds the ground: 256 volumes, which an
  // 8-bit stencil reads as 0.
  const test::LoadedScene s = test::loadWithAdjacency("stack:256");
  const glm::vec4 light = s.scene.light;
  SilhouetteExtractor extractor(s.adjacency);
  const ShadowVolumeGeometry volume = buildShadowVolume(s.adjacency, extractor.extract(light), light);
  // On the ground, on the line from the light through a point of the plates off their diagonal.
  const glm::dvec3 l = glm::dvec3(light), through(0.3, 1.5, -0.2);
  const glm::dvec3 ground = l + (through - l) * (l.y / (l.y - through.y));
  EXPECT_NEAR(test::windingNumber(ground + glm::dvec3(0, 1e-3, 0), volume), 256.0, 1e-6);
  EXPECT_GE(boundOf(s.scene, light), 256u);
  EXPECT_GE(boundOf(s.scene, glm::vec4(0.1f, 1.0f, 0.2f, 0.0f)), 256u);
}

TEST(OverlapBound, OneTriangleAndNone) {
  const Scene one = test::handScene({{0, 0, 0}, {1, 0, 0}, {0, 0, 1}}, {{0, 1, 2}});
  EXPECT_EQ(boundOf(one, glm::vec4(0.2f, 3.0f, 0.2f, 1.0f)), 1u);
  EXPECT_EQ(boundOf(one, glm::vec4(0.0f, 1.0f, 0.0f, 0.0f)), 1u);
  // The light on the triangle: it meets every direction, still one frustum.
  EXPECT_EQ(boundOf(one, glm::vec4(0.2f, 0.0f, 0.2f, 1.0f)), 1u);
  const Scene none = test::handScene({{0, 0, 0}}, {});
  EXPECT_EQ(boundOf(none, glm::vec4(0.0f, 1.0f, 0.0f, 1.0f)), 0u);
}

TEST(OverlapBound, StaysLowWhereVolumesDoNotPileUp) {
  // Spheres side by side under an overhead light: a direction crosses a few of them, so the
  // bound leaves the 8-bit stencil in use.
  for (const char* name : {"default", "spheres:10x10:segments=16"}) {
    const Scene scene = test::loadWithAdjacency(name).scene;
    const uint32_t bound = boundOf(scene, scene.light);
    EXPECT_LT(bound, 255u) << name;
    EXPECT_GE(bound, 2u) << name;
  }
}

}  // namespace
}  // namespace sombra
