// The reference G-buffer: view convention, hit positions, triangles and camera-facing normals.
#include "sombra/reference/gbuffer.hpp"

#include <cmath>

#include <gtest/gtest.h>

#include "reference/hand_scenes.hpp"
#include "sombra/reference/embree_scene.hpp"
#include "sombra/reference/pinhole_rays.hpp"

namespace sombra {
namespace {

TEST(PinholeRays, CentreLooksAlongViewAndRowZeroIsTop) {
  Camera camera;
  camera.position = {1.0f, 2.0f, 3.0f};
  camera.direction = {0.0f, 0.0f, -2.0f};
  camera.up = {0.0f, 1.0f, 0.0f};
  camera.fovYDegrees = 90.0f;
  const PinholeRays rays(camera, 200, 100);
  EXPECT_EQ(rays.origin(), camera.position);
  const glm::vec3 centre = rays.direction(100.0f, 50.0f);
  EXPECT_NEAR(centre.x, 0.0f, 1e-6f);
  EXPECT_NEAR(centre.y, 0.0f, 1e-6f);
  EXPECT_FLOAT_EQ(centre.z, -1.0f);
  // fov 90: the top edge is 1 above the axis at distance 1, the right edge 2 to the right.
  const glm::vec3 topLeft = rays.direction(0.0f, 0.0f);
  EXPECT_NEAR(topLeft.x, -2.0f, 1e-6f);
  EXPECT_NEAR(topLeft.y, 1.0f, 1e-6f);
  const glm::vec3 bottomRight = rays.direction(200.0f, 100.0f);
  EXPECT_NEAR(bottomRight.x, 2.0f, 1e-6f);
  EXPECT_NEAR(bottomRight.y, -1.0f, 1e-6f);
}

TEST(GBuffer, HitsLieOnTheGroundWithUpwardNormalsWhateverTheWinding) {
  const Scene scene = test::groundAndOccluder(glm::vec4(0.0f, 4.0f, 0.0f, 1.0f));
  const EmbreeScene embree(scene);
  EXPECT_EQ(embree.triangleCount(), 4u);
  const GBuffer g = traceGBuffer(embree, scene, scene.camera, 130, 70);
  ASSERT_EQ(g.width, 130u);
  ASSERT_EQ(g.height, 70u);
  ASSERT_EQ(g.position.size(), 130u * 70u);
  uint64_t seen[4] = {0, 0, 0, 0}, background = 0;
  for (size_t i = 0; i < g.triangle.size(); ++i) {
    const uint32_t t = g.triangle[i];
    if (t == GBuffer::kNoHit) {
      ++background;
      EXPECT_EQ(g.position[i], glm::vec3(0.0f));
      continue;
    }
    ASSERT_LT(t, 4u);
    ++seen[t];
    const float planeY = t < 2 ? 0.0f : test::kOccluderY;
    EXPECT_NEAR(g.position[i].y, planeY, 1e-5f) << "pixel " << i;
    EXPECT_EQ(g.normal[i], glm::vec3(0.0f, 1.0f, 0.0f)) << "pixel " << i << " triangle " << t;
  }
  for (uint64_t count : seen) EXPECT_GT(count, 20u);
  EXPECT_GT(background, 100u);
  // The camera looks down at the scene: sky in the top row, ground in the bottom row.
  EXPECT_EQ(g.triangle[0], GBuffer::kNoHit);
  EXPECT_NE(g.triangle[g.triangle.size() - 1], GBuffer::kNoHit);
}

TEST(GBuffer, NormalsFaceTheCameraFromBelowToo) {
  Scene scene = test::groundAndOccluder(glm::vec4(0.0f, 4.0f, 0.0f, 1.0f));
  scene.camera.position = {0.0f, -5.0f, 0.0f};
  scene.camera.direction = {0.0f, 1.0f, 0.0f};
  scene.camera.up = {0.0f, 0.0f, 1.0f};
  const EmbreeScene embree(scene);
  const GBuffer g = traceGBuffer(embree, scene, scene.camera, 32, 32);
  for (size_t i = 0; i < g.triangle.size(); ++i) {
    ASSERT_LT(g.triangle[i], 2u) << "pixel " << i;
    EXPECT_EQ(g.normal[i], glm::vec3(0.0f, -1.0f, 0.0f)) << "pixel " << i;
  }
}

TEST(EmbreeScene, EmptySceneHitsNothing) {
  Scene scene;
  const EmbreeScene embree(scene);
  const GBuffer g = traceGBuffer(embree, scene, scene.camera, 8, 8);
  for (uint32_t t : g.triangle) EXPECT_EQ(t, GBuffer::kNoHit);
}

}  // namespace
}  // namespace sombra
