#include "sombra/scene/validate.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <limits>
#include <string>

#include "scene/scene_test_support.hpp"

namespace sombra {
namespace {

using test::expectContains;
using test::inputErrorMessage;

Scene twoTriangles() {
  Scene scene;
  scene.name = "two.obj";
  scene.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {1, 1, 0}};
  scene.triangles = {{0, 1, 2}, {1, 3, 2}};
  scene.meshes = {MeshRange{"a", 0, 1, glm::vec3(0.8f)}, MeshRange{"b", 1, 1, glm::vec3(0.8f)}};
  return scene;
}

void expectRejected(const std::function<void(Scene&)>& breakIt, const std::string& problem) {
  Scene scene = twoTriangles();
  breakIt(scene);
  const std::string message = inputErrorMessage([&] { validateScene(scene); });
  expectContains(message, "two.obj: ");
  expectContains(message, problem);
}

TEST(Validate, AcceptsAWellFormedScene) { EXPECT_NO_THROW(validateScene(twoTriangles())); }

TEST(Validate, AcceptsEmptyMeshRangesAndDirectionalLights) {
  Scene scene = twoTriangles();
  scene.meshes.insert(scene.meshes.begin() + 1, MeshRange{"empty", 1, 0, glm::vec3(0.8f)});
  scene.light = glm::vec4(0.0f, 1.0f, 0.0f, 0.0f);
  EXPECT_NO_THROW(validateScene(scene));
}

TEST(Validate, RejectsNoTriangles) {
  expectRejected(
      [](Scene& s) {
        s.triangles.clear();
        s.meshes.clear();
      },
      "no triangles");
}

TEST(Validate, RejectsNonFinitePositionsByIndex) {
  expectRejected([](Scene& s) { s.positions[2].y = std::numeric_limits<float>::quiet_NaN(); }, "position 2 ");
  expectRejected([](Scene& s) { s.positions[3].z = std::numeric_limits<float>::infinity(); },
                 "position 3 is not finite");
}

TEST(Validate, RejectsOutOfRangeIndicesByTriangle) {
  expectRejected([](Scene& s) { s.triangles[1].z = 4; }, "triangle 1 has index out of range");
}

TEST(Validate, RejectsMeshesThatDoNotCoverTheTriangles) {
  expectRejected([](Scene& s) { s.meshes.clear(); }, "meshes cover 0 triangles, the scene has 2");
  expectRejected([](Scene& s) { s.meshes[1].firstTriangle = 2; }, "mesh 1 'b' starts at triangle 2, expected 1");
  expectRejected([](Scene& s) { s.meshes[0].triangleCount = 2; }, "mesh 1 'b' starts at triangle 1, expected 2");
  expectRejected([](Scene& s) { s.meshes[1].triangleCount = 2; }, "meshes cover 3 triangles");
}

TEST(Validate, RejectsBadLights) {
  expectRejected([](Scene& s) { s.light = glm::vec4(0.0f); }, "light is all zero");
  expectRejected([](Scene& s) { s.light.x = std::numeric_limits<float>::quiet_NaN(); }, "light");
  expectRejected([](Scene& s) { s.light.w = std::numeric_limits<float>::infinity(); }, "not finite");
}

TEST(Validate, RejectsBadCameras) {
  expectRejected([](Scene& s) { s.camera.direction = glm::vec3(0.0f); }, "camera direction is zero");
  expectRejected([](Scene& s) { s.camera.up = glm::vec3(0.0f, 0.0f, 2.0f); }, "parallel");
  expectRejected([](Scene& s) { s.camera.position.x = std::numeric_limits<float>::infinity(); },
                 "camera is not finite");
  expectRejected([](Scene& s) { s.camera.fovYDegrees = 180.0f; }, "field of view");
}

}  // namespace
}  // namespace sombra
