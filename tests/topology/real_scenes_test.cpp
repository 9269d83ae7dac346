// Exact topology counts of the real scenes, as measured by an independent script
// (../shared/scenes/README.md).
#include <gtest/gtest.h>

#include <filesystem>

#include "sombra/scene/load.hpp"
#include "sombra/topology/adjacency.hpp"
#include "sombra/topology/analyze.hpp"

namespace sombra {
namespace {

struct Expected {
  const char* file;
  uint64_t triangles, welded, edges, boundary, manifold, nonManifold, degenerate;
};

class RealSceneTopology : public testing::TestWithParam<Expected> {};

TEST_P(RealSceneTopology, CountsMatchTheSceneReadme) {
  const Expected& x = GetParam();
  const std::string path = std::string(SOMBRA_SCENES_DIR) + "/" + x.file;
  if (!std::filesystem::exists(path)) GTEST_SKIP() << path << " not present";
  const Scene scene = loadScene(path);
  const TopologyReport r = analyzeTopology(scene, buildAdjacency(scene));
  EXPECT_EQ(r.triangles, x.triangles);
  EXPECT_EQ(r.weldedVertices, x.welded);
  EXPECT_EQ(r.uniqueEdges, x.edges);
  EXPECT_EQ(r.boundaryEdges, x.boundary);
  EXPECT_EQ(r.manifoldEdges, x.manifold);
  EXPECT_EQ(r.nonManifoldEdges, x.nonManifold);
  EXPECT_EQ(r.degenerateTriangles, x.degenerate);
}

INSTANTIATE_TEST_SUITE_P(
    Scenes, RealSceneTopology,
    testing::Values(Expected{"sponza-dabrovic/sponza.obj", 66454, 34796, 101333, 3804, 97048, 481, 0},
                    Expected{"sibenik/sibenik.obj", 75284, 40122, 116307, 8084, 107198, 1025, 2},
                    Expected{"conference/conference.obj", 331179, 152612, 428595, 36264, 380034, 12297, 52670},
                    Expected{"stanford-dragon/dragon_vrip.ply", 871414, 435545, 1306959, 0, 1306959, 0, 108},
                    Expected{"stanford-dragon/dragon_vrip_res2.ply", 202520, 100250, 301207, 0, 298673, 2534, 0},
                    Expected{"stanford-dragon/dragon_vrip_res3.ply", 47794, 22998, 69509, 0, 67415, 2094, 0},
                    Expected{"stanford-dragon/dragon_vrip_res4.ply", 11102, 5205, 15796, 0, 14993, 803, 0},
                    Expected{"stanford-bunny/bunny-glmark2-closed.obj", 69666, 34835, 104499, 0, 104499, 0, 0},
                    Expected{"stanford-bunny/npm-bunny-converted.obj", 3674, 1839, 5511, 0, 5511, 0, 0},
                    Expected{"utah-teapot/teapot.obj", 992, 529, 1520, 64, 1456, 0, 0}),
    [](const testing::TestParamInfo<Expected>& info) {
      std::string name = info.param.file;
      name = name.substr(name.find('/') + 1);
      for (char& c : name)
        if (!isalnum(static_cast<unsigned char>(c))) c = '_';
      return name;
    });

// Conference: 1,180 edges whose two triangles wind the same way.
TEST(RealSceneTopology, ConferenceSameWindingEdges) {
  const std::string path = std::string(SOMBRA_SCENES_DIR) + "/conference/conference.obj";
  if (!std::filesystem::exists(path)) GTEST_SKIP() << path << " not present";
  const Scene scene = loadScene(path);
  EXPECT_EQ(analyzeTopology(scene, buildAdjacency(scene)).sameWindingEdges, 1180u);
}

}  // namespace
}  // namespace sombra
