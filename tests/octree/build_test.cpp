// Build parameters, the Eq. 7.4 estimate and the memory budget.
#include "octree/octree_test_support.hpp"

namespace sombra {
namespace {

TEST(OctreeBuild, EstimateFollowsEquation74) {
  // Sibenik's 117,342 edges: Table 7.5 "New" 13, 59, 258 MB at depths 3, 4, 5 (within Eq. 7.4's ~6 % + c).
  const double mb3 = estimateOctreeBytes(117342, test::parameters(3, 1.0f)) / 1048576.0;
  const double mb5 = estimateOctreeBytes(117342, test::parameters(5, 1.0f)) / 1048576.0;
  EXPECT_NEAR(mb3, 13.0, 3.0);
  EXPECT_NEAR(mb5, 258.0, 40.0);
  const double basic = estimateOctreeBytes(117342, test::parameters(5, 1.0f, OctreeCompression::AllSiblings)) / 1048576.0;
  EXPECT_NEAR(basic, 0.30 * 0.117342 * 32768, 1.0);
}

TEST(OctreeBuild, RefusesOverBudget) {
  const auto p = test::prepare("default");
  OctreeBuildOptions options;
  options.budgetBytes = 1000;
  try {
    buildOctree(p.adjacency, p.scene.bounds(), test::parameters(5, 1.0f), options);
    ADD_FAILURE() << "built over budget";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("--octree-budget"), std::string::npos) << e.what();
  }
}

TEST(OctreeBuild, RejectsBadParameters) {
  const auto p = test::prepare("cube-edge");
  EXPECT_THROW(buildOctree(p.adjacency, p.scene.bounds(), test::parameters(0, 1.0f)), std::invalid_argument);
  EXPECT_THROW(buildOctree(p.adjacency, p.scene.bounds(), test::parameters(7, 1.0f)), std::invalid_argument);
  EXPECT_THROW(buildOctree(p.adjacency, p.scene.bounds(), test::parameters(3, 0.0f)), std::invalid_argument);
  EXPECT_THROW(buildOctree(p.adjacency, p.scene.bounds(), test::parameters(3, NAN)), std::invalid_argument);
}

TEST(OctreeBuild, LightsOutsideOrDirectionalFallBackToBruteForce) {
  const auto p = test::prepare("cube-edge");
  const Octree octree = buildOctree(p.adjacency, p.scene.bounds(), test::parameters(3, 1.0f));
  const OctreeExtractor extractor(octree, p.adjacency);
  for (const glm::vec4 light : {glm::vec4(1.0f, 4.0f, 0.0f, 1.0f), glm::vec4(0.3f, 1.0f, 0.2f, 0.0f),
                                glm::vec4(0.0f, 0.5f, 0.0f, 2.0f)}) {
    EXPECT_FALSE(extractor.covers(light)) << test::describe(light);
    EXPECT_TRUE(test::sameSilhouette(test::definitionSilhouette(p.adjacency, light), extractor.extract(light), light));
  }
}

TEST(OctreeBuild, SceneLightOfCubeEdgeInsideAScaledOctree) {
  // cube-edge's light (1, 4, 0) lies in the plane of the face x = 1: PE everywhere near it.
  const auto p = test::prepare("cube-edge");
  const Octree octree = buildOctree(p.adjacency, p.scene.bounds(), test::parameters(4, 4.0f));
  const OctreeExtractor extractor(octree, p.adjacency);
  ASSERT_TRUE(extractor.covers(p.scene.light));
  EXPECT_TRUE(test::sameSilhouette(test::definitionSilhouette(p.adjacency, p.scene.light),
                                   extractor.extract(p.scene.light), p.scene.light));
}

}  // namespace
}  // namespace sombra
