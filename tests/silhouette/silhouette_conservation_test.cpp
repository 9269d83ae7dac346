// The silhouette is a 1-cycle for ReferenceEdge (every kernel) and Robust3 under any light,
// including lights exactly in triangle planes, on vertices and edge midpoints, and directional
// lights along triangle planes; Naive is not (the thesis' Fig. 5.2 artifact).
#include <gtest/gtest.h>

#include <ostream>

#include <fmt/core.h>

#include "missing_scenes.hpp"
#include "silhouette/test_support.hpp"
#include "sombra/silhouette/conservation.hpp"
#include "sombra/silhouette/extractor.hpp"

namespace sombra {
namespace {

struct SceneCase {
  const char* scene;
  size_t lightsPerKind;  // LightGenerator::mixed: 7 kinds
};
void PrintTo(const SceneCase& c, std::ostream* os) { *os << c.scene << ", " << c.lightsPerKind << " lights per kind"; }

std::string lightText(const glm::vec4& l) { return fmt::format("({}, {}, {}, {})", l.x, l.y, l.z, l.w); }

// Extracts every light with the algorithm and kernel; returns the lights with violations, the
// first few described in `firstFailures`.
struct Violations {
  uint64_t lights = 0;
  uint64_t vertices = 0;
  std::string firstFailures;
};
Violations countViolations(SilhouetteExtractor& extractor, const std::vector<glm::vec4>& lights,
                           MultiplicityAlgorithm algorithm, SilhouetteKernel kernel) {
  Violations v;
  for (const glm::vec4& light : lights) {
    const ConservationReport r = checkConservation(extractor.adjacency(), extractor.extract(light, algorithm, kernel));
    if (r.violatingVertices == 0) continue;
    if (v.lights < 3)
      v.firstFailures += fmt::format("  light {}: {} vertices, imbalance {}\n", lightText(light), r.violatingVertices,
                                     r.totalImbalance);
    ++v.lights;
    v.vertices += r.violatingVertices;
  }
  return v;
}

class Conservation : public testing::TestWithParam<SceneCase> {};

TEST_P(Conservation, HoldsForReferenceEdgeAndRobust3) {
  const SceneCase c = GetParam();
  if (!test::sceneAvailable(c.scene)) GTEST_SKIP() << c.scene << " not found";
  const test::LoadedScene s = test::loadWithAdjacency(c.scene);
  test::LightGenerator generator(s.adjacency, s.scene.bounds(), 20210);
  const std::vector<glm::vec4> lights = generator.mixed(c.lightsPerKind);
  SilhouetteExtractor extractor(s.adjacency);

  for (const SilhouetteKernel kernel : {SilhouetteKernel::Scalar, SilhouetteKernel::Simd, SilhouetteKernel::Threads}) {
    const Violations v = countViolations(extractor, lights, MultiplicityAlgorithm::ReferenceEdge, kernel);
    EXPECT_EQ(v.lights, 0u) << "reference-edge " << toString(kernel) << " on " << c.scene << ", " << lights.size()
                            << " lights:\n"
                            << v.firstFailures;
  }
  const Violations robust = countViolations(extractor, lights, MultiplicityAlgorithm::Robust3, SilhouetteKernel::Scalar);
  EXPECT_EQ(robust.lights, 0u) << "robust3 on " << c.scene << ":\n" << robust.firstFailures;

  const Violations naive = countViolations(extractor, lights, MultiplicityAlgorithm::Naive, SilhouetteKernel::Scalar);
  fmt::print("{}: {} lights; naive violates conservation for {} of them ({} vertices)\n", c.scene, lights.size(),
             naive.lights, naive.vertices);
}

INSTANTIATE_TEST_SUITE_P(Scenes, Conservation,
                         testing::Values(SceneCase{"cube-edge", 400}, SceneCase{"utah-teapot/teapot.obj", 300},
                                         SceneCase{"stanford-bunny/npm-bunny-converted.obj", 300},
                                         SceneCase{"stanford-dragon/dragon_vrip_res4.ply", 150},
                                         SceneCase{"stanford-dragon/dragon_vrip_res3.ply", 40},
                                         SceneCase{"sibenik/sibenik.obj", 30},
                                         SceneCase{"sponza-dabrovic/sponza.obj", 30},
                                         SceneCase{"conference/conference.obj", 30},
                                         SceneCase{"stanford-dragon/dragon_vrip_res2.ply", 10},
                                         SceneCase{"stanford-dragon/dragon_vrip.ply", 3},
                                         SceneCase{"stanford-bunny/bunny-glmark2-closed.obj", 15},
                                         SceneCase{"default", 40}, SceneCase{"spheres:3x3:segments=16", 40},
                                         SceneCase{"random-spheres:12", 40}, SceneCase{"hairball:16", 30}),
                         [](const auto& info) { return test::testNameOf(info.param.scene); });

// Fig. 5.2: Kim's per-edge light planes put a triangle's three edges on different sides when the
// light is in or next to its plane, so a vertex ends up with unbalanced silhouette edges.
TEST(NaiveConservation, BreaksForLightsInTrianglePlanes) {
  uint64_t violations = 0, lightsTested = 0;
  test::MissingScenes missing;
  for (const char* name : {"cube-edge", "utah-teapot/teapot.obj", "stanford-bunny/npm-bunny-converted.obj"}) {
    if (!test::sceneAvailable(name)) {
      missing.note(test::sceneSpec(name));
      continue;
    }
    const test::LoadedScene s = test::loadWithAdjacency(name);
    test::LightGenerator generator(s.adjacency, s.scene.bounds(), 7);
    std::vector<glm::vec4> lights;
    for (int i = 0; i < 300; ++i) {
      lights.push_back(generator.onTrianglePlane());
      lights.push_back(generator.nearTrianglePlane());
      lights.push_back(generator.onEdgeMidpoint());
    }
    SilhouetteExtractor extractor(s.adjacency);
    const Violations v = countViolations(extractor, lights, MultiplicityAlgorithm::Naive, SilhouetteKernel::Scalar);
    fmt::print("{}: naive violates for {} of {} in-plane lights ({} vertices)\n", name, v.lights, lights.size(),
               v.vertices);
    violations += v.lights;
    lightsTested += lights.size();
  }
  EXPECT_GT(violations, 0u) << "naive conserved for all " << lightsTested << " in-plane lights";
  missing.skipIfAny();
}

// The cube-edge scene's own light lies exactly in the plane of the face x = 1.
TEST(CubeEdge, SceneLightConservesWithReferenceEdge) {
  const test::LoadedScene s = test::loadWithAdjacency("cube-edge");
  SilhouetteExtractor extractor(s.adjacency);
  for (const auto algorithm : {MultiplicityAlgorithm::ReferenceEdge, MultiplicityAlgorithm::Robust3}) {
    const auto kernel = algorithm == MultiplicityAlgorithm::ReferenceEdge ? SilhouetteKernel::Threads
                                                                         : SilhouetteKernel::Scalar;
    const ConservationReport r = checkConservation(s.adjacency, extractor.extract(s.scene.light, algorithm, kernel));
    EXPECT_EQ(r.violatingVertices, 0u) << toString(algorithm);
    EXPECT_EQ(r.totalImbalance, 0) << toString(algorithm);
  }
}

}  // namespace
}  // namespace sombra
