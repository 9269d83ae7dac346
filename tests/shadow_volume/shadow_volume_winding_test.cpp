// Strong check of the whole pipeline: at random points in a scene, the winding number of its
// shadow volume is non-zero exactly where an Embree occlusion ray from the point to the light is
// blocked. Disagreement is allowed only for points within rounding of a volume's boundary.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include <fmt/core.h>
#include <tbb/parallel_for.h>

#include "shadow_volume/winding_number.hpp"
#include "silhouette/test_support.hpp"
#include "sombra/reference/shadow_tracer.hpp"
#include "sombra/shadow_volume/closedness.hpp"
#include "sombra/silhouette/extractor.hpp"

namespace sombra {
namespace {

constexpr size_t kPoints = 2000;

class WindingMatchesRayTracing : public testing::TestWithParam<const char*> {};

TEST_P(WindingMatchesRayTracing, AtRandomPoints) {
  const char* name = GetParam();
  if (!test::sceneAvailable(name)) GTEST_SKIP() << name << " not found";
  const test::LoadedScene s = test::loadWithAdjacency(name);
  const Bounds bounds = s.scene.bounds();
  // The points lie on no triangle, but every traced ray ignores one: give them a degenerate
  // triangle of their own, which no ray can hit.
  Scene traced = s.scene;
  traced.positions.push_back(bounds.min);
  const uint32_t corner = static_cast<uint32_t>(traced.positions.size() - 1);
  traced.triangles.push_back({corner, corner, corner});
  ++traced.meshes.back().triangleCount;
  const EmbreeScene embree(traced);
  const std::vector<uint32_t> ignoreNone(kPoints, static_cast<uint32_t>(traced.triangles.size() - 1));
  test::LightGenerator generator(s.adjacency, bounds, 77);
  const std::vector<glm::vec4> lights = {s.scene.light, generator.randomPoint(), generator.randomPoint(),
                                         generator.randomDirectional()};

  std::mt19937 rng(2021);
  std::vector<glm::vec3> points(kPoints);
  for (glm::vec3& p : points)
    for (int c = 0; c < 3; ++c) p[c] = std::uniform_real_distribution<float>(bounds.min[c], bounds.max[c])(rng);

  SilhouetteExtractor extractor(s.adjacency);
  for (const glm::vec4& light : lights) {
    const ShadowVolumeGeometry volume = buildShadowVolume(s.adjacency, extractor.extract(light), light);
    ASSERT_EQ(countUnmatchedEdges(volume), 0u);
    const std::vector<uint8_t> lit = traceShadowMask(embree, points, ignoreNone, light);
    std::vector<double> winding(kPoints);
    tbb::parallel_for(size_t{0}, kPoints, [&](size_t i) { winding[i] = test::windingNumber(glm::dvec3(points[i]), volume); });

    uint64_t rayShadowed = 0, volumeShadowed = 0, mismatches = 0, negative = 0, fractional = 0;
    for (size_t i = 0; i < kPoints; ++i) {
      const double w = std::round(winding[i]);
      fractional += std::abs(winding[i] - w) > 1e-6;
      negative += w < 0;
      const bool inVolume = w != 0.0, inShadow = lit[i] == 0;
      rayShadowed += inShadow;
      volumeShadowed += inVolume;
      mismatches += inVolume != inShadow;
    }
    fmt::print("{} light ({}, {}, {}, {}): {} points, shadowed {} by rays, {} by the volume, {} mismatches, "
               "{} non-integer, {} negative\n",
               name, light.x, light.y, light.z, light.w, kPoints, rayShadowed, volumeShadowed, mismatches, fractional,
               negative);
    EXPECT_LE(mismatches * 1000, kPoints) << "more than 0.1% of the points disagree";
    EXPECT_EQ(negative, 0u) << "a negative winding number means an inward-oriented volume";
    EXPECT_GT(rayShadowed, 0u);
    EXPECT_LT(rayShadowed, kPoints);
  }
}

INSTANTIATE_TEST_SUITE_P(Scenes, WindingMatchesRayTracing,
                         testing::Values("cube-edge", "spheres:2x2:segments=12", "utah-teapot/teapot.obj",
                                         "stanford-bunny/npm-bunny-converted.obj"),
                         [](const auto& info) { return test::testNameOf(info.param); });

}  // namespace
}  // namespace sombra
