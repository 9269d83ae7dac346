// The viewer's geometry without a window: projection and line drawing of the overlays, the
// camera controls, the stage history of the graphs.
#include <cmath>
#include <set>

#include <gtest/gtest.h>

#include "camera_control.hpp"
#include "projection.hpp"
#include "silhouette_overlay.hpp"
#include "sombra/reference/pinhole_rays.hpp"
#include "stage_history.hpp"

namespace sombra::cli::view {
namespace {

Camera testCamera() {
  Camera c;
  c.position = {1.0f, 2.0f, 8.0f};
  c.direction = {-0.2f, -0.3f, -1.0f};
  c.up = {0.0f, 1.0f, 0.1f};
  c.fovYDegrees = 55.0f;
  return c;
}

TEST(ViewProjection, InvertsThePrimaryRays) {
  const Camera camera = testCamera();
  const PinholeRays rays(camera, 160, 120);
  const ViewProjection projection(camera, 160, 120);
  for (const glm::vec2 pixel : {glm::vec2(0.5f, 0.5f), glm::vec2(80.0f, 60.0f), glm::vec2(159.5f, 3.25f)})
    for (const float t : {0.5f, 3.0f, 40.0f}) {
      const auto projected = projection.project(rays.origin() + t * rays.direction(pixel.x, pixel.y));
      ASSERT_TRUE(projected);
      EXPECT_NEAR(projected->x, pixel.x, 2e-3f);
      EXPECT_NEAR(projected->y, pixel.y, 2e-3f);
    }
  EXPECT_FALSE(projection.project(camera.position - camera.direction));
}

TEST(ViewProjection, ClipsSegmentsAtTheNearPlaneAndTakesPointsAtInfinity) {
  const Camera camera = testCamera();
  const ViewProjection projection(camera, 160, 120);
  const PinholeRays rays(camera, 160, 120);
  const glm::vec3 front = rays.origin() + 5.0f * rays.direction(40.0f, 30.0f);
  const glm::vec3 behind = camera.position - 3.0f * glm::normalize(camera.direction);
  const auto segment = projection.projectSegment(front, behind);
  ASSERT_TRUE(segment);
  EXPECT_NEAR((*segment)[0].x, 40.0f, 2e-3f);
  EXPECT_NEAR((*segment)[0].y, 30.0f, 2e-3f);
  EXPECT_TRUE(std::isfinite((*segment)[1].x) && std::isfinite((*segment)[1].y));
  EXPECT_FALSE(projection.projectSegment(behind, behind + glm::vec3(1.0f, 0.0f, 0.0f)));

  // A point at infinity projects where the points far along its direction do.
  const glm::vec3 direction = rays.direction(100.0f, 20.0f);
  const auto toInfinity = projection.projectSegment(glm::vec4(front, 1.0f), glm::vec4(direction, 0.0f));
  ASSERT_TRUE(toInfinity);
  EXPECT_NEAR((*toInfinity)[1].x, 100.0f, 1e-2f);
  EXPECT_NEAR((*toInfinity)[1].y, 20.0f, 1e-2f);
}

TEST(ViewProjection, MovesPointsInTheImagePlane) {
  const Camera camera = testCamera();
  const ViewProjection projection(camera, 160, 120);
  const PinholeRays rays(camera, 160, 120);
  const glm::vec3 point = rays.origin() + 4.0f * rays.direction(50.0f, 70.0f);
  const auto moved = projection.project(projection.moveInImagePlane(point, {12.0f, -5.0f}));
  ASSERT_TRUE(moved);
  EXPECT_NEAR(moved->x, 62.0f, 2e-3f);
  EXPECT_NEAR(moved->y, 65.0f, 2e-3f);
}

TEST(DrawLine, ColoursThePixelsTheSegmentCrossesAndClipsToTheImage) {
  Image image(12, 6, 3);
  drawLine(image, {0.5f, 2.5f}, {9.5f, 2.5f}, {255, 0, 0});
  drawLine(image, {-50.0f, 4.5f}, {100.0f, 4.5f}, {0, 255, 0});
  for (uint32_t y = 0; y < 6; ++y)
    for (uint32_t x = 0; x < 12; ++x) {
      const uint8_t* rgb = &image.pixels[(y * 12 + x) * 3];
      const bool red = y == 2 && x <= 9, green = y == 4;
      EXPECT_EQ(rgb[0], red ? 255 : 0) << x << "," << y;
      EXPECT_EQ(rgb[1], green ? 255 : 0) << x << "," << y;
      EXPECT_EQ(rgb[2], 0) << x << "," << y;
    }
}

TEST(MultiplicityColour, OneColourPerMultiplicity) {
  std::set<Rgb> colours;
  for (const int m : {-3, -2, -1, 1, 2, 3}) colours.insert(multiplicityColour(m));
  EXPECT_EQ(colours.size(), 6u);
  EXPECT_EQ(multiplicityColour(5), multiplicityColour(3));
}

Bounds unitBounds() {
  Bounds b;
  b.extend({-1.0f, -1.0f, -1.0f});
  b.extend({1.0f, 1.0f, 1.0f});
  return b;
}

void expectSameCamera(const Camera& a, const Camera& b) {
  EXPECT_EQ(a.position, b.position);
  EXPECT_EQ(a.direction, b.direction);
  EXPECT_EQ(a.up, b.up);
  EXPECT_EQ(a.fovYDegrees, b.fovYDegrees);
}

TEST(CameraControl, NoInputKeepsTheCameraBitForBit) {
  const Camera start = testCamera();
  CameraControl control(start, unitBounds());
  control.update(CameraInput{{}, {}, 0.0f, 0.016f});
  expectSameCamera(control.camera(), start);
  control.setMode(CameraMode::Orbit);
  control.update(CameraInput{{}, {}, 0.0f, 0.016f});
  expectSameCamera(control.camera(), start);
}

TEST(CameraControl, FliesAlongTheViewAndTurnsWithoutRolling) {
  const Camera start = testCamera();
  CameraControl control(start, unitBounds());
  const float speed = 0.5f * unitBounds().diagonal();
  control.update(CameraInput{{0.0f, 0.0f, 1.0f}, {}, 0.0f, 2.0f});
  const glm::vec3 expected = start.position + 2.0f * speed * glm::normalize(start.direction);
  EXPECT_NEAR(glm::length(control.camera().position - expected), 0.0f, 1e-5f);

  control.update(CameraInput{{}, {40.0f, 10.0f}, 0.0f, 0.016f});
  const Camera& turned = control.camera();
  EXPECT_GT(glm::length(glm::normalize(turned.direction) - glm::normalize(start.direction)), 0.1f);
  EXPECT_EQ(turned.up, start.up);  // turning keeps the up vector: no roll
}

TEST(CameraControl, OrbitsAroundTheSceneCentreAndZooms) {
  const Camera start = testCamera();
  CameraControl control(start, unitBounds());
  control.setMode(CameraMode::Orbit);
  const float distance = glm::length(start.position);
  control.update(CameraInput{{}, {80.0f, -30.0f}, 0.0f, 0.016f});
  const Camera& c = control.camera();
  EXPECT_NEAR(glm::length(c.position), distance, 1e-4f * distance);
  EXPECT_NEAR(glm::dot(glm::normalize(c.direction), -glm::normalize(c.position)), 1.0f, 1e-5f);
  control.update(CameraInput{{}, {}, 2.0f, 0.016f});
  EXPECT_NEAR(glm::length(control.camera().position), distance * 0.81f, 1e-4f * distance);
}

TEST(StageHistory, KeepsTheLastFramesOfEveryStageAligned) {
  StageHistory history(3);
  history.add({{"total", 1.0}});
  history.add({{"total", 2.0}, {"shadow", 0.5}});
  history.add({{"total", 3.0}});
  history.add({{"total", 4.0}, {"shadow", 1.5}});
  ASSERT_EQ(history.series().size(), 2u);
  EXPECT_EQ(history.series().at("total"), (std::vector<float>{2.0f, 3.0f, 4.0f}));
  EXPECT_EQ(history.series().at("shadow"), (std::vector<float>{0.5f, 0.0f, 1.5f}));
  history.clear();
  EXPECT_TRUE(history.series().empty());
}

}  // namespace
}  // namespace sombra::cli::view
