// Shading with the scene's materials: every triangle takes the colour of its mesh range.
#include "sombra/reference/scene_shading.hpp"

#include <gtest/gtest.h>

#include "reference/hand_scenes.hpp"
#include "sombra/image/shading.hpp"
#include "sombra/reference/embree_scene.hpp"
#include "sombra/reference/shadow_tracer.hpp"

namespace sombra {
namespace {

TEST(SceneShading, TrianglesTakeTheirMeshColour) {
  Scene scene = test::groundAndOccluder(glm::vec4(0.0f, 4.0f, 0.0f, 1.0f));
  scene.meshes[0].baseColor = {0.1f, 0.2f, 0.3f};
  scene.meshes[1].baseColor = {0.9f, 0.8f, 0.7f};
  const std::vector<glm::vec3> colors = triangleBaseColors(scene);
  ASSERT_EQ(colors.size(), 4u);
  EXPECT_EQ(colors[0], scene.meshes[0].baseColor);
  EXPECT_EQ(colors[1], scene.meshes[0].baseColor);
  EXPECT_EQ(colors[2], scene.meshes[1].baseColor);
  EXPECT_EQ(colors[3], scene.meshes[1].baseColor);
}

TEST(SceneShading, ShadowedGroundIsAmbientGroundColour) {
  // Light straight above the occluder: the ground right below its centre is in shadow.
  Scene scene = test::groundAndOccluder(glm::vec4(0.0f, 4.0f, 0.0f, 1.0f));
  scene.meshes[0].baseColor = {0.5f, 0.25f, 1.0f};
  scene.camera.position = {0.0f, 0.5f, 0.0f};  // between ground and occluder, looking down
  scene.camera.direction = {0.0f, -1.0f, 0.0f};
  scene.camera.up = {0.0f, 0.0f, -1.0f};
  const EmbreeScene embree(scene);
  const GBuffer g = traceGBuffer(embree, scene, scene.camera, 8, 8);
  const std::vector<uint8_t> mask = traceShadowMask(embree, g, scene.light);
  const Image image = shadeScene(scene, g, mask);
  const size_t centre = 4 * 8 + 4;
  ASSERT_LT(g.triangle[centre], 2u);
  ASSERT_EQ(mask[centre], 0);
  EXPECT_EQ(image.pixels[3 * centre + 0], linearToSrgb8(0.5f * kAmbient));
  EXPECT_EQ(image.pixels[3 * centre + 1], linearToSrgb8(0.25f * kAmbient));
  EXPECT_EQ(image.pixels[3 * centre + 2], linearToSrgb8(1.0f * kAmbient));
}

}  // namespace
}  // namespace sombra
