// sombra's readers make the scene Assimp made before them (meshes, names, triangle ranges, base
// colours, every triangle's corners), the coordinates differing at most by Assimp's misrounding.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <string>

#include "scene/scene_test_support.hpp"
#include "sombra/scene/import.hpp"

namespace sombra {
namespace {

using test::TempDir;

// Within a few float ulps: Assimp's own number parser is not correctly rounded.
bool nearlyEqual(float a, float b) { return std::fabs(a - b) <= 4e-7f * std::max(std::fabs(a), std::fabs(b)) + 1e-30f; }

void expectSameScene(const std::string& path) {
  const Scene own = importScene(path);
  const Scene assimp = importScene(path, {Importer::Assimp, 0.0});
  ASSERT_EQ(own.meshes.size(), assimp.meshes.size());
  for (size_t m = 0; m < own.meshes.size(); ++m) {
    SCOPED_TRACE("mesh " + std::to_string(m));
    EXPECT_EQ(own.meshes[m].name, assimp.meshes[m].name);
    EXPECT_EQ(own.meshes[m].firstTriangle, assimp.meshes[m].firstTriangle);
    EXPECT_EQ(own.meshes[m].triangleCount, assimp.meshes[m].triangleCount);
    EXPECT_EQ(own.meshes[m].baseColor, assimp.meshes[m].baseColor);
  }
  ASSERT_EQ(own.triangles.size(), assimp.triangles.size());
  uint64_t far = 0;
  for (size_t t = 0; t < own.triangles.size(); ++t)
    for (int k = 0; k < 3; ++k) {
      const glm::vec3 a = own.positions[own.triangles[t][k]], b = assimp.positions[assimp.triangles[t][k]];
      for (int c = 0; c < 3; ++c) far += !nearlyEqual(a[c], b[c]);
    }
  EXPECT_EQ(far, 0u) << "coordinates further apart than Assimp's rounding";
}

TEST(ReaderMatchesAssimp, ObjGroupsObjectsAndMaterials) {
  const TempDir dir;
  dir.write("m.mtl", "newmtl red\nKd 1 0 0\nnewmtl blue\nKd 0 0 1\n");
  expectSameScene(dir.write("groups.obj",
                            "mtllib m.mtl\nv 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nusemtl red\nf 1 2 3\n"
                            "g a b\nf 1 2 3\ng a b\nf 1 3 4\no x  y\nf 1 2 3 4\nusemtl red\nf 1 2 3\n"
                            "usemtl other\nusemtl blue\nf -1 -2 -3\no x\nf 1 2 3\ng\nf 2 3 4\nusemtl red\nf 1 2 4\n"));
  expectSameScene(dir.write("plain.obj", "v 0 0 0\nv 1 0 0\nv 1 1 0\nf 1 2 3\nf 1/1 2/2 3/3\nf 1//1 2//1 3//1\n"));
}

TEST(ReaderMatchesAssimp, StlSolidsAndBinaryColour) {
  const TempDir dir;
  const std::string facet =
      "facet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1 0 0\nvertex 0 1 0\nendloop\nendfacet\n";
  expectSameScene(
      dir.write("solids.stl", "solid first one\n" + facet + facet + "endsolid first\nsolid\n" + facet + "endsolid\n"));
  std::string binary = "COLOR=";
  binary += std::string("\xff\x80\x00\xff", 4);
  binary.resize(80, ' ');
  binary += std::string("\x01\0\0\0", 4) + std::string(12, '\0');
  for (const float v : {0.0f, 0.0f, 0.0f, 1.0f, 0.0f, 0.0f, 0.0f, 1.0f, 0.0f})
    binary.append(reinterpret_cast<const char*>(&v), 4);
  binary += std::string(2, '\0');
  expectSameScene(dir.write("colour.stl", binary));
}

class RealSceneMatchesAssimp : public testing::TestWithParam<const char*> {};

TEST_P(RealSceneMatchesAssimp, SameMeshesAndCorners) {
  const std::string path = std::string(SOMBRA_SCENES_DIR) + "/" + GetParam();
  if (!std::filesystem::exists(path)) GTEST_SKIP() << path << " is absent";
  expectSameScene(path);
}

// The smaller real scenes (the larger ones take long under ASan); Sponza has 68 groups.
INSTANTIATE_TEST_SUITE_P(Readme, RealSceneMatchesAssimp,
                         testing::Values("sponza-dabrovic/sponza.obj", "stanford-dragon/dragon_vrip_res4.ply",
                                         "stanford-bunny/npm-bunny-converted.obj", "utah-teapot/teapot.obj"));

}  // namespace
}  // namespace sombra
