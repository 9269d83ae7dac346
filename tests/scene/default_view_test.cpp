#include "sombra/scene/default_view.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "scene/scene_test_support.hpp"

namespace sombra {
namespace {

Bounds box(const glm::vec3& min, const glm::vec3& max) {
  Bounds b;
  b.extend(min);
  b.extend(max);
  return b;
}

// Extent (6, 2, 3) has diagonal exactly 7.
const Bounds kBounds = box({-1, 0, 2}, {5, 2, 5});

TEST(DefaultView, LightIsAboveAndBesideTheCenter) {
  const glm::vec4 light = defaultLight(kBounds);
  const glm::vec4 expected(2.0f + 0.2f * 6, 1.0f + 0.6f * 2 + 0.05f * 7, 3.5f + 0.3f * 3, 1.0f);
  for (int i = 0; i < 4; ++i) EXPECT_FLOAT_EQ(light[i], expected[i]) << i;
}

TEST(DefaultView, CameraLooksAtTheCenterFromOutside) {
  const Camera camera = defaultCamera(kBounds);
  const glm::vec3 center(2.0f, 1.0f, 3.5f);
  const glm::vec3 offset = glm::normalize(glm::vec3(-0.6f, 0.5f, 1.0f)) * (1.1f * 7.0f);
  for (int i = 0; i < 3; ++i) {
    EXPECT_FLOAT_EQ(camera.position[i], center[i] + offset[i]) << i;
    EXPECT_FLOAT_EQ(camera.position[i] + camera.direction[i], center[i]) << i;
  }
  EXPECT_EQ(camera.up, glm::vec3(0, 1, 0));
  EXPECT_EQ(camera.fovYDegrees, 50.0f);
}

TEST(DefaultView, APointSceneStillGetsAValidView) {
  const Bounds point = box({1, 1, 1}, {1, 1, 1});
  const Camera camera = defaultCamera(point);
  EXPECT_NEAR(glm::length(camera.direction), 1.1f, 1e-6f);
  EXPECT_GT(defaultLight(point).y, 1.0f);
}

TEST(DefaultView, SetDefaultViewUsesTheSceneBounds) {
  Scene scene;
  scene.positions = {{-1, 0, 2}, {5, 2, 5}, {0, 1, 3}};
  setDefaultView(scene);
  EXPECT_EQ(scene.light, defaultLight(kBounds));
  EXPECT_EQ(scene.camera.position, defaultCamera(kBounds).position);
  EXPECT_EQ(scene.camera.direction, defaultCamera(kBounds).direction);
}

}  // namespace
}  // namespace sombra
