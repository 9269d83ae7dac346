// The octree silhouette equals brute-force ReferenceEdge extraction exactly (same instances and
// multiplicities) for random lights in the octree volume, lights on voxel boundaries, a hair off
// triangle planes and on edges, also far from the origin.
#include <filesystem>

#include "octree/octree_test_support.hpp"

namespace sombra {
namespace {

using test::expectExact;
using test::parameters;
using test::prepare;

TEST(OctreeExactness, BruteForceIsTheDefinition) {
  const auto p = prepare("default");
  const Octree octree = buildOctree(p.adjacency, p.scene.bounds(), parameters(2, 1.5f));
  for (const glm::vec4& light : test::testLights(octree, p.adjacency, 20, 20, 7)) {
    const Silhouette brute =
        extractSilhouette(p.adjacency, light, MultiplicityAlgorithm::ReferenceEdge, SilhouetteKernel::Scalar);
    EXPECT_TRUE(test::sameSilhouette(test::definitionSilhouette(p.adjacency, light), brute, light));
  }
}

TEST(OctreeExactness, CubeEdge) { expectExact(prepare("cube-edge"), parameters(4, 2.0f), 2000, 2000, 1); }

TEST(OctreeExactness, CubeEdgeDepthOne) { expectExact(prepare("cube-edge"), parameters(1, 1.0f), 500, 500, 2); }

TEST(OctreeExactness, DefaultScene) { expectExact(prepare("default"), parameters(3, 1.2f), 1000, 1000, 3); }

TEST(OctreeExactness, RandomSpheres) {
  expectExact(prepare("random-spheres:6:segments=8"), parameters(4, 1.0f), 1000, 1000, 4);
}

TEST(OctreeExactness, AllSiblingsCompression) {
  expectExact(prepare("default"), parameters(3, 1.0f, OctreeCompression::AllSiblings), 500, 500, 5);
}

TEST(OctreeExactness, SmallGroupsMovedDown) {
  expectExact(prepare("default"), parameters(3, 1.0f, OctreeCompression::Bitmask8, 16), 500, 500, 6);
}

// CAD coordinates: the default scene moved by 2^17 on every axis, where a float's step is 1/64 and
// triangle planes are large numbers of which the light's offsets take the last bits.
TEST(OctreeExactness, FarFromTheOrigin) {
  test::PreparedScene p{loadScene("default"), {}};
  for (glm::vec3& v : p.scene.positions) v += glm::vec3(131072.0f);
  p.adjacency = buildAdjacency(p.scene);
  expectExact(p, parameters(3, 1.0f), 500, 500, 8);
}

class RealScene : public ::testing::TestWithParam<std::tuple<const char*, uint32_t, float, uint32_t>> {};

TEST_P(RealScene, MatchesBruteForce) {
  const auto [file, depth, scale, lights] = GetParam();
  const std::string path = test::scenePath(file);
  if (!std::filesystem::exists(path)) GTEST_SKIP() << path << " is absent";
  expectExact(prepare(path), parameters(depth, scale), lights, lights, 11);
}

INSTANTIATE_TEST_SUITE_P(Scenes, RealScene,
                         ::testing::Values(std::make_tuple("utah-teapot/teapot.obj", 4u, 1.5f, 1500u),
                                           std::make_tuple("stanford-bunny/npm-bunny-converted.obj", 4u, 2.0f, 800u),
                                           std::make_tuple("stanford-dragon/dragon_vrip_res4.ply", 3u, 1.0f, 400u),
                                           std::make_tuple("sibenik/sibenik.obj", 3u, 1.0f, 150u)));

}  // namespace
}  // namespace sombra
