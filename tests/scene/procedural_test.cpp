#include "sombra/scene/procedural.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <string>
#include <utility>

#include "scene/scene_test_support.hpp"
#include "sombra/scene/validate.hpp"

namespace sombra {
namespace {

using test::expectContains;
using test::inputErrorMessage;

uint64_t sphereTriangles(uint64_t segments) { return segments * (segments - 2); }

struct CountCase {
  const char* spec;
  uint64_t triangles;
  size_t meshes;
};

std::ostream& operator<<(std::ostream& out, const CountCase& c) { return out << c.spec; }

class ProceduralCount : public testing::TestWithParam<CountCase> {};

TEST_P(ProceduralCount, MatchesTheFormulaAndValidates) {
  const Scene scene = makeProceduralScene(GetParam().spec);
  EXPECT_EQ(scene.name, GetParam().spec);
  EXPECT_EQ(scene.triangles.size(), GetParam().triangles);
  EXPECT_EQ(scene.meshes.size(), GetParam().meshes);
  EXPECT_NO_THROW(validateScene(scene));
}

INSTANTIATE_TEST_SUITE_P(Formulas, ProceduralCount,
                         testing::Values(CountCase{"spheres:1x1", sphereTriangles(32) + 2, 2},
                                         CountCase{"spheres:10x10", 100 * sphereTriangles(32) + 2, 101},
                                         CountCase{"spheres:3x2:segments=4", 6 * sphereTriangles(4) + 2, 7},
                                         CountCase{"spheres:7x5:segments=10", 35 * sphereTriangles(10) + 2, 36},
                                         CountCase{"spheres:32x32:segments=32", 1024 * 960 + 2, 1025},
                                         CountCase{"random-spheres:5", 5 * sphereTriangles(32) + 2, 6},
                                         CountCase{"random-spheres:3:segments=6", 3 * sphereTriangles(6) + 2, 4},
                                         CountCase{"hairball:10", 10 * 6 * 48 * 2 + 2, 11},
                                         CountCase{"hairball:1", 576 + 2, 2}, CountCase{"stack:256", 2 * 256 + 2, 257},
                                         CountCase{"cube-edge", 12 + 2, 2}, CountCase{"box", 12 + 2, 2},
                                         CountCase{"default", 9 * 960 + 6 + 10 + 2, 12}));

// Directed edge (a, b) -> how many triangles traverse it.
std::map<std::pair<uint32_t, uint32_t>, int> directedEdges(const Scene& scene, const MeshRange& mesh) {
  std::map<std::pair<uint32_t, uint32_t>, int> edges;
  for (uint32_t t = mesh.firstTriangle; t < mesh.firstTriangle + mesh.triangleCount; ++t) {
    const glm::uvec3 tri = scene.triangles[t];
    ++edges[{tri.x, tri.y}];
    ++edges[{tri.y, tri.z}];
    ++edges[{tri.z, tri.x}];
  }
  return edges;
}

// Closed and consistently wound: every directed edge once, and its reverse once.
void expectClosedOriented(const Scene& scene, const MeshRange& mesh) {
  const auto edges = directedEdges(scene, mesh);
  for (const auto& [edge, count] : edges) {
    EXPECT_EQ(count, 1) << mesh.name << ": edge " << edge.first << "-" << edge.second;
    const auto reverse = edges.find({edge.second, edge.first});
    EXPECT_TRUE(reverse != edges.end()) << mesh.name << ": edge " << edge.first << "-" << edge.second
                                        << " has no reverse (open)";
  }
}

// Volume enclosed by a closed mesh, positive when it is wound outwards.
double signedVolume(const Scene& scene, const MeshRange& mesh) {
  double volume = 0.0;
  for (uint32_t t = mesh.firstTriangle; t < mesh.firstTriangle + mesh.triangleCount; ++t) {
    const glm::uvec3 tri = scene.triangles[t];
    volume += glm::dot(glm::dvec3(scene.positions[tri.x]),
                       glm::cross(glm::dvec3(scene.positions[tri.y]), glm::dvec3(scene.positions[tri.z]))) /
              6.0;
  }
  return volume;
}

TEST(ProceduralSpheres, AreClosedAndWoundOutwards) {
  for (const char* spec : {"spheres:1x1:segments=4", "spheres:1x1:segments=6", "spheres:2x1:segments=32"}) {
    SCOPED_TRACE(spec);
    const Scene scene = makeProceduralScene(spec);
    for (size_t m = 0; m + 1 < scene.meshes.size(); ++m) {
      expectClosedOriented(scene, scene.meshes[m]);
      // Inscribed in a unit sphere: less than 4/3 pi, at least the octahedron's (segments = 4) 4/3.
      const double volume = signedVolume(scene, scene.meshes[m]);
      EXPECT_GT(volume, 4.0 / 3.0 - 1e-4);
      EXPECT_LT(volume, 4.0 / 3.0 * 3.14159266);
    }
  }
}

TEST(ProceduralCubeEdge, LightLiesInThePlaneOfASideFace) {
  const Scene scene = makeProceduralScene("cube-edge");
  const MeshRange& cube = scene.meshes.front();
  EXPECT_EQ(cube.name, "cube");
  expectClosedOriented(scene, cube);
  EXPECT_DOUBLE_EQ(signedVolume(scene, cube), 8.0);
  EXPECT_EQ(scene.light, glm::vec4(1.0f, 4.0f, 0.0f, 1.0f));
  // The side face x = 1: its triangles' corners all have x exactly 1, like the light.
  int sideTriangles = 0;
  for (uint32_t t = 0; t < cube.triangleCount; ++t) {
    const glm::uvec3 tri = scene.triangles[t];
    if (scene.positions[tri.x].x == 1.0f && scene.positions[tri.y].x == 1.0f && scene.positions[tri.z].x == 1.0f)
      ++sideTriangles;
  }
  EXPECT_EQ(sideTriangles, 2);
}

TEST(ProceduralBox, ClosedBoxStandsOnTheGround) {
  const Scene scene = makeProceduralScene("box");
  const MeshRange& box = scene.meshes.front();
  EXPECT_EQ(box.name, "box");
  expectClosedOriented(scene, box);
  EXPECT_DOUBLE_EQ(signedVolume(scene, box), 8.0);
  // Its bottom face lies in the ground's plane y = 0, exactly.
  int bottom = 0;
  for (uint32_t t = 0; t < box.triangleCount; ++t) {
    const glm::uvec3 tri = scene.triangles[t];
    bottom += scene.positions[tri.x].y == 0.0f && scene.positions[tri.y].y == 0.0f && scene.positions[tri.z].y == 0.0f;
  }
  EXPECT_EQ(bottom, 2);
  for (uint32_t t = scene.meshes.back().firstTriangle; t < scene.triangles.size(); ++t)
    for (int k = 0; k < 3; ++k) EXPECT_EQ(scene.positions[scene.triangles[t][k]].y, 0.0f);
}

TEST(ProceduralDefault, HasANonManifoldFinAndAnOpenBox) {
  const Scene scene = makeProceduralScene("default");
  std::map<std::string, const MeshRange*> byName;
  for (const auto& mesh : scene.meshes) byName[mesh.name] = &mesh;
  ASSERT_TRUE(byName.count("fin") && byName.count("open box") && byName.count("ground"));

  // The fin's shared edge (vertices 0 and 1 of the mesh, either direction) has three triangles.
  std::map<std::pair<uint32_t, uint32_t>, int> undirected;
  for (const auto& [edge, count] : directedEdges(scene, *byName["fin"]))
    undirected[std::minmax(edge.first, edge.second)] += count;
  int maxTriangles = 0;
  for (const auto& [edge, count] : undirected) maxTriangles = std::max(maxTriangles, count);
  EXPECT_EQ(maxTriangles, 3);

  // The open box has a boundary: the 4 edges of the missing top.
  const auto box = directedEdges(scene, *byName["open box"]);
  int boundary = 0;
  for (const auto& [edge, count] : box) boundary += box.count({edge.second, edge.first}) == 0;
  EXPECT_EQ(byName["open box"]->triangleCount, 10u);
  EXPECT_EQ(boundary, 4);
}

// Every scene: the light is above everything, the ground is the last mesh, at or below every
// object vertex (the box stands on it), and catches the shadow of every object vertex, and the
// camera has every object vertex in front of it within its fov.
TEST(ProceduralStaging, LightAboveGroundCatchesShadowsCameraSeesObjects) {
  for (const char* spec : {"spheres:4x3", "random-spheres:20", "hairball:30", "stack:8", "cube-edge", "box", "default"}) {
    SCOPED_TRACE(spec);
    const Scene scene = makeProceduralScene(spec);
    const MeshRange& ground = scene.meshes.back();
    ASSERT_EQ(ground.name, "ground");
    ASSERT_EQ(ground.triangleCount, 2u);
    Bounds groundBounds;
    for (uint32_t t = ground.firstTriangle; t < ground.firstTriangle + 2; ++t)
      for (uint32_t i : {scene.triangles[t].x, scene.triangles[t].y, scene.triangles[t].z})
        groundBounds.extend(scene.positions[i]);
    EXPECT_EQ(groundBounds.min.y, groundBounds.max.y);
    const glm::uvec3 g = scene.triangles[ground.firstTriangle];
    EXPECT_GT(glm::cross(scene.positions[g.y] - scene.positions[g.x], scene.positions[g.z] - scene.positions[g.x]).y,
              0.0f);

    const glm::vec3 light(scene.light);
    EXPECT_EQ(scene.light.w, 1.0f);
    const glm::vec3 view = glm::normalize(scene.camera.direction);
    const float halfFov = glm::radians(scene.camera.fovYDegrees) / 2.0f;
    for (uint32_t t = 0; t < ground.firstTriangle; ++t) {
      for (uint32_t i : {scene.triangles[t].x, scene.triangles[t].y, scene.triangles[t].z}) {
        const glm::vec3 p = scene.positions[i];
        ASSERT_GT(light.y, p.y);
        ASSERT_GE(p.y, groundBounds.max.y);
        const glm::vec3 shadow = light + (p - light) * ((light.y - groundBounds.max.y) / (light.y - p.y));
        ASSERT_TRUE(shadow.x > groundBounds.min.x && shadow.x < groundBounds.max.x && shadow.z > groundBounds.min.z &&
                    shadow.z < groundBounds.max.z)
            << "shadow of vertex " << i << " at (" << shadow.x << ", " << shadow.z << ") is off the ground";
        ASSERT_LT(std::acos(glm::dot(view, glm::normalize(p - scene.camera.position))), halfFov)
            << "vertex " << i << " is outside the camera's view";
      }
    }
  }
}

TEST(ProceduralDeterminism, SameSpecSameScene) {
  for (const char* spec : {"random-spheres:7:segments=8", "hairball:5", "spheres:2x3", "default"}) {
    SCOPED_TRACE(spec);
    const Scene a = makeProceduralScene(spec);
    const Scene b = makeProceduralScene(spec);
    ASSERT_EQ(a.positions.size(), b.positions.size());
    for (size_t i = 0; i < a.positions.size(); ++i) ASSERT_EQ(a.positions[i], b.positions[i]) << "position " << i;
    EXPECT_EQ(a.triangles, b.triangles);
    EXPECT_EQ(a.light, b.light);
  }
}

// The random centres and radii come from std::mt19937 through a fixed mapping, so the poles of the
// first random sphere (its first and last vertex: centre +- radius along y, no trigonometry) are
// these on every platform.
TEST(ProceduralDeterminism, RandomSpheresAreTheSameEverywhere) {
  const Scene scene = makeProceduralScene("random-spheres:3:segments=4");
  const size_t sphereVertices = 2 + 4;
  const glm::vec3 north = scene.positions[0], south = scene.positions[sphereVertices - 1];
  EXPECT_EQ(north, glm::vec3(-0x1.1caeeep+1f, 0x1.a96516p+1f, 0x1.25ab78p+0f));
  EXPECT_EQ(south, glm::vec3(-0x1.1caeeep+1f, 0x1.62772ep+0f, 0x1.25ab78p+0f));
}

TEST(ProceduralSpec, RecognisesTheNames) {
  for (const char* spec :
       {"spheres:2x2", "spheres:", "spheres", "random-spheres:3", "hairball:", "stack:3", "cube-edge", "box", "default", "default:x"})
    EXPECT_TRUE(isProceduralSpec(spec)) << spec;
  for (const char* spec : {"teapot.obj", "C:/scenes/a.obj", "sphere:2x2", "", "Default", "../shared/x.ply"})
    EXPECT_FALSE(isProceduralSpec(spec)) << spec;
}

struct BadSpec {
  const char* spec;
  const char* problem;  // part of the message
};

std::ostream& operator<<(std::ostream& out, const BadSpec& c) { return out << c.spec; }

class ProceduralBadSpec : public testing::TestWithParam<BadSpec> {};

TEST_P(ProceduralBadSpec, ThrowsInputErrorNamingSpecAndExpectation) {
  const std::string message = inputErrorMessage([&] { makeProceduralScene(GetParam().spec); });
  expectContains(message, std::string(GetParam().spec) + ": ");
  expectContains(message, GetParam().problem);
}

INSTANTIATE_TEST_SUITE_P(
    Specs, ProceduralBadSpec,
    testing::Values(BadSpec{"spheres:0x3", "at least 1"}, BadSpec{"spheres:3x0", "at least 1"},
                    BadSpec{"spheres:abc", "expected spheres:NxM"}, BadSpec{"spheres:3x", "not a number"},
                    BadSpec{"spheres:x3", "not a number"}, BadSpec{"spheres:-3x3", "not a number"},
                    BadSpec{"spheres:3x3x3", "not a number"}, BadSpec{"spheres", "expected spheres:NxM"},
                    BadSpec{"spheres:3x3:segments=5", "segments=5 is not an even S >= 4; expected spheres:NxM[:segments=S] with N, M >= 1 and even S >= 4"},
                    BadSpec{"spheres:3x3:segments=2", "segments=2 is not an even S >= 4"},
                    BadSpec{"spheres:3x3:segments=", "not a number"}, BadSpec{"spheres:3x3:rings=4", "unknown option"},
                    BadSpec{"spheres:3x3:segments=8:more", "expected spheres:NxM"},
                    BadSpec{"spheres:99999999999x1", "not a number"}, BadSpec{"spheres:40000x40000", "more than"},
                    BadSpec{"random-spheres:0", "at least 1"}, BadSpec{"random-spheres:", "expected random-spheres:N"},
                    BadSpec{"random-spheres:2:segments=3", "segments=3 is not an even S >= 4; expected random-spheres:N[:segments=S] with N >= 1 and even S >= 4"}, BadSpec{"hairball:", "expected hairball:N"},
                    BadSpec{"hairball:-1", "not a number"}, BadSpec{"hairball:1:2", "expected hairball:N"},
                    BadSpec{"hairball:4000000", "more than"}, BadSpec{"stack:0", "at least 1"},
                    BadSpec{"stack", "expected stack:N"}, BadSpec{"cube-edge:1", "no parameters"},
                    BadSpec{"default:x", "no parameters"}, BadSpec{"box:2", "no parameters"}, BadSpec{"cubes:3", "unknown procedural scene"},
                    BadSpec{"", "unknown procedural scene"}));

}  // namespace
}  // namespace sombra
