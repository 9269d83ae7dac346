#include "sombra/scene/import.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cstring>
#include <filesystem>
#include <string>
#include <vector>

#include "scene/scene_test_support.hpp"
#include "sombra/scene/validate.hpp"

namespace sombra {
namespace {

using test::expectContains;
using test::inputErrorMessage;
using test::TempDir;

struct RealScene {
  const char* path;    // relative to SOMBRA_SCENES_DIR
  uint32_t triangles;  // T of the scenes' README
};

std::ostream& operator<<(std::ostream& out, const RealScene& scene) { return out << scene.path; }

class RealSceneImport : public testing::TestWithParam<RealScene> {};

TEST_P(RealSceneImport, HasTheReadmeTriangleCount) {
  if (!std::filesystem::is_directory(SOMBRA_SCENES_DIR)) GTEST_SKIP() << SOMBRA_SCENES_DIR << " is absent";
  const std::string path = std::string(SOMBRA_SCENES_DIR) + "/" + GetParam().path;
  const Scene scene = importScene(path);
  EXPECT_EQ(scene.triangles.size(), GetParam().triangles);
  EXPECT_GT(scene.meshes.size(), 0u);
  EXPECT_EQ(scene.name, path);
  EXPECT_NO_THROW(validateScene(scene));
}

INSTANTIATE_TEST_SUITE_P(Readme, RealSceneImport,
                         testing::Values(RealScene{"sponza-dabrovic/sponza.obj", 66454},
                                         RealScene{"sibenik/sibenik.obj", 75284},
                                         RealScene{"conference/conference.obj", 331179},
                                         RealScene{"stanford-dragon/dragon_vrip.ply", 871414},
                                         RealScene{"stanford-dragon/dragon_vrip_res2.ply", 202520},
                                         RealScene{"stanford-dragon/dragon_vrip_res3.ply", 47794},
                                         RealScene{"stanford-dragon/dragon_vrip_res4.ply", 11102},
                                         RealScene{"stanford-bunny/bunny-glmark2-closed.obj", 69666},
                                         RealScene{"stanford-bunny/npm-bunny-converted.obj", 3674},
                                         RealScene{"utah-teapot/teapot.obj", 992}));

const char* const kTriangleObj = "v 0 0 0\nv 1 0 0\nv 0 1 0\n";

double signedAreaZ(const Scene& scene) {
  double area = 0.0;
  for (const auto& t : scene.triangles) {
    const glm::vec3 a = scene.positions[t.x], b = scene.positions[t.y], c = scene.positions[t.z];
    area += 0.5 * glm::cross(b - a, c - a).z;
  }
  return area;
}

TEST(Import, SplitsPolygonsIntoNMinus2TrianglesAndDropsPointsAndLines) {
  const TempDir dir;
  const std::string path = dir.write("shapes.obj",
                                     "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nv -1 0.5 0\n"
                                     "f 1 2 3\nf 1 2 3 4\nf 1 2 3 4 5\nl 1 2\np 3\n");
  const Scene scene = importScene(path);
  EXPECT_EQ(scene.triangles.size(), 1u + 2u + 3u);
  const std::vector<glm::vec3> fileVertices{{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}, {-1, 0.5f, 0}};
  for (const auto& t : scene.triangles) {
    for (uint32_t corner : {t.x, t.y, t.z}) {
      const glm::vec3 p = scene.positions[corner];
      EXPECT_NE(std::find(fileVertices.begin(), fileVertices.end(), p), fileVertices.end())
          << "(" << p.x << ", " << p.y << ", " << p.z << ") is not a vertex of the file";
    }
  }
  EXPECT_DOUBLE_EQ(signedAreaZ(scene), 0.5 + 1.0 + 1.5);
}

// Fans from the first corner would cover area outside these polygons and have triangles facing -z;
// ears cover exactly them, all facing +z.
TEST(Import, CutsConcavePolygonsIntoEars) {
  const TempDir dir;
  const std::string path = dir.write("concave.obj",
                                     "v 0 0 0\nv 2 0 0\nv 2 1 0\nv 1 1 0\nv 1 2 0\nv 0 2 0\n"  // L, area 3
                                     "v 0 0 1\nv 2 1 1\nv 0 2 1\nv 1 1 1\n"                    // dart, area 1.5
                                     "f 5 6 1 2 3 4\nf 8 10 9 7\n");
  const Scene scene = importScene(path);
  ASSERT_EQ(scene.triangles.size(), 4u + 2u);
  for (size_t i = 0; i < scene.triangles.size(); ++i) {
    const glm::uvec3 t = scene.triangles[i];
    const glm::vec3 a = scene.positions[t.x], b = scene.positions[t.y], c = scene.positions[t.z];
    EXPECT_GT(glm::cross(b - a, c - a).z, 0.0f) << "triangle " << i << " is flipped or degenerate";
  }
  EXPECT_DOUBLE_EQ(signedAreaZ(scene), 3.0 + 1.5);
}

TEST(Import, KeepsEveryTriangleOfDegeneratePolygons) {
  const TempDir dir;
  const std::string path = dir.write("collinear.obj",
                                     "v 0 0 0\nv 1 0 0\nv 2 0 0\nv 3 0 0\nv 4 0 0\n"
                                     "f 1 2 3 4 5\nf 1 2 1 2 1 2\nf 1 1 1 1\n");
  EXPECT_EQ(importScene(path).triangles.size(), 3u + 4u + 2u);
}

TEST(Import, KeepsDegenerateAndDuplicateTriangles) {
  const TempDir dir;
  const std::string path =
      dir.write("degenerate.obj", std::string(kTriangleObj) + "f 1 2 3\nf 1 2 3\nf 1 1 2\nf 2 2 2\n");
  EXPECT_EQ(importScene(path).triangles.size(), 4u);
}

// Written as text with an external buffer: a triangle instanced by a translated and scaled child
// node and by a mirrored root node.
TEST(Import, AppliesNodeTransformsPerInstance) {
  const TempDir dir;
  const std::array<float, 9> triangle{0, 0, 0, 1, 0, 0, 0, 1, 0};
  std::string buffer(sizeof(triangle), '\0');
  std::memcpy(buffer.data(), triangle.data(), sizeof(triangle));
  dir.write("tri.bin", buffer);
  const std::string path = dir.write("instances.gltf", R"({
    "asset": {"version": "2.0"},
    "scene": 0,
    "scenes": [{"nodes": [0, 2]}],
    "nodes": [{"name": "parent", "translation": [10, 0, 0], "scale": [2, 2, 2], "children": [1]},
              {"name": "child", "translation": [0, 5, 0], "mesh": 0},
              {"name": "mirror", "scale": [-1, 1, 1], "mesh": 0}],
    "meshes": [{"name": "tri", "primitives": [{"attributes": {"POSITION": 0}, "material": 0}]}],
    "materials": [{"pbrMetallicRoughness": {"baseColorFactor": [0.25, 0.5, 0.75, 1.0]}}],
    "buffers": [{"uri": "tri.bin", "byteLength": 36}],
    "bufferViews": [{"buffer": 0, "byteOffset": 0, "byteLength": 36}],
    "accessors": [{"bufferView": 0, "componentType": 5126, "count": 3, "type": "VEC3",
                   "min": [0, 0, 0], "max": [1, 1, 0]}]
  })");
  const Scene scene = importScene(path);
  ASSERT_EQ(scene.triangles.size(), 2u);
  ASSERT_EQ(scene.meshes.size(), 2u);
  for (const MeshRange& mesh : scene.meshes) {
    EXPECT_EQ(mesh.name, "tri");
    EXPECT_EQ(mesh.triangleCount, 1u);
    EXPECT_EQ(mesh.baseColor, glm::vec3(0.25f, 0.5f, 0.75f));
  }
  // child: world = T(10, 0, 0) S(2) T(0, 5, 0).
  const glm::uvec3 child = scene.triangles[0];
  EXPECT_EQ(scene.positions[child.x], glm::vec3(10, 10, 0));
  EXPECT_EQ(scene.positions[child.y], glm::vec3(12, 10, 0));
  EXPECT_EQ(scene.positions[child.z], glm::vec3(10, 12, 0));
  // mirror: x negated and the winding reversed, so the triangle still faces +z.
  const glm::uvec3 mirror = scene.triangles[1];
  const glm::vec3 a = scene.positions[mirror.x], b = scene.positions[mirror.y], c = scene.positions[mirror.z];
  EXPECT_EQ(a, glm::vec3(0, 0, 0));
  EXPECT_EQ(b, glm::vec3(0, 1, 0));
  EXPECT_EQ(c, glm::vec3(-1, 0, 0));
  EXPECT_GT(glm::cross(b - a, c - a).z, 0.0f);
}

TEST(Import, SetsTheDefaultViewFromBounds) {
  const TempDir dir;
  const Scene scene = importScene(dir.write("one.obj", std::string(kTriangleObj) + "f 1 2 3\n"));
  EXPECT_EQ(scene.light.w, 1.0f);
  EXPECT_GT(scene.light.y, 1.0f);
  EXPECT_NO_THROW(validateScene(scene));
}

TEST(ImportError, MissingFile) {
  const TempDir dir;
  const std::string path = dir.write("present.obj", "") + ".missing";
  const std::string message = inputErrorMessage([&] { importScene(path); });
  expectContains(message, path);
  expectContains(message, "no such file");
}

TEST(ImportError, Directory) {
  const TempDir dir;
  const std::string path = std::filesystem::path(dir.write("x.obj", "")).parent_path().string();
  const std::string message = inputErrorMessage([&] { importScene(path); });
  expectContains(message, path);
  expectContains(message, "not a regular file");
}

TEST(ImportError, UnknownFormat) {
  const TempDir dir;
  const std::string path = dir.write("garbage.xyz1", std::string("\x01\x02\x03 not a mesh \xff\xfe", 18));
  const std::string message = inputErrorMessage([&] { importScene(path); });
  expectContains(message, path);
  expectContains(message, "Assimp");
}

TEST(ImportError, GarbageObj) {
  const TempDir dir;
  const std::string path = dir.write("garbage.obj", std::string("\x01\x02\x03 not a mesh\n\xff\xfe\n", 18));
  const std::string message = inputErrorMessage([&] { importScene(path); });
  expectContains(message, path);
}

TEST(ImportError, EmptyObj) {
  const TempDir dir;
  const std::string path = dir.write("empty.obj", "");
  const std::string message = inputErrorMessage([&] { importScene(path); });
  expectContains(message, path);
}

TEST(ImportError, ObjWithoutFaces) {
  const TempDir dir;
  const std::string path = dir.write("points.obj", kTriangleObj);
  const std::string message = inputErrorMessage([&] { importScene(path); });
  expectContains(message, path);
  expectContains(message, "no triangles");
}

TEST(ImportError, NanVertex) {
  const TempDir dir;
  const std::string path = dir.write("nan.obj", "v 0 0 0\nv nan 0 0\nv 0 1 0\nf 1 2 3\n");
  const std::string message = inputErrorMessage([&] { importScene(path); });
  expectContains(message, path);
  expectContains(message, "not finite");
  expectContains(message, "vertex 1 ");
}

TEST(ImportError, InfVertex) {
  const TempDir dir;
  const std::string path = dir.write("inf.obj", "v 0 0 0\nv 1 0 0\nv 0 inf 0\nf 1 2 3\n");
  const std::string message = inputErrorMessage([&] { importScene(path); });
  expectContains(message, path);
  expectContains(message, "not finite");
}

TEST(ImportError, FaceIndexOutOfRange) {
  const TempDir dir;
  const std::string path = dir.write("range.obj", std::string(kTriangleObj) + "f 1 2 7\n");
  const std::string message = inputErrorMessage([&] { importScene(path); });
  expectContains(message, path);
  expectContains(message, "out of range");
}

}  // namespace
}  // namespace sombra
