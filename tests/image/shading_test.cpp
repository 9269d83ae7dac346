// Lambert + ambient shading: exact sRGB values of hand-made G-buffer pixels.
#include "sombra/image/shading.hpp"

#include <cmath>

#include <gtest/gtest.h>

namespace sombra {
namespace {

TEST(Shading, SrgbEncodingEndpointsAndMidGrey) {
  EXPECT_EQ(linearToSrgb8(0.0f), 0);
  EXPECT_EQ(linearToSrgb8(1.0f), 255);
  EXPECT_EQ(linearToSrgb8(-1.0f), 0);
  EXPECT_EQ(linearToSrgb8(2.0f), 255);
  EXPECT_EQ(linearToSrgb8(0.2158605f), 128);  // sRGB 128 / 255
  EXPECT_EQ(linearToSrgb8(0.001f), 3);        // linear segment: 12.92 * 0.001 * 255 = 3.29
}

// Four pixels: lit facing the light, shadowed, lit at 60 degrees, background.
GBuffer fourPixels() {
  GBuffer g;
  g.width = 2;
  g.height = 2;
  g.position = {glm::vec3(0.0f), glm::vec3(0.0f), glm::vec3(0.0f), glm::vec3(0.0f)};
  g.normal = {glm::vec3(0, 1, 0), glm::vec3(0, 1, 0), glm::vec3(std::sqrt(0.75f), 0.5f, 0.0f), glm::vec3(0.0f)};
  g.triangle = {0, 1, 0, GBuffer::kNoHit};
  return g;
}

TEST(Shading, LambertWithAmbientUnderTheMask) {
  const GBuffer g = fourPixels();
  const std::vector<uint8_t> mask = {1, 0, 1, 1};
  const std::vector<glm::vec3> base = {glm::vec3(1.0f, 0.5f, 0.25f), glm::vec3(0.8f)};
  for (const glm::vec4 light : {glm::vec4(0.0f, 3.0f, 0.0f, 1.0f), glm::vec4(0.0f, 6.0f, 0.0f, 2.0f),
                                glm::vec4(0.0f, 1.0f, 0.0f, 0.0f)}) {
    const Image image = shadeGBuffer(g, mask, base, light);
    ASSERT_EQ(image.channels, 3u);
    ASSERT_EQ(image.pixels.size(), 12u);
    // Pixel 0: full light, colour = base.
    EXPECT_EQ(image.pixels[0], linearToSrgb8(1.0f));
    EXPECT_EQ(image.pixels[1], linearToSrgb8(0.5f));
    EXPECT_EQ(image.pixels[2], linearToSrgb8(0.25f));
    // Pixel 1: shadow, ambient only.
    EXPECT_EQ(image.pixels[3], linearToSrgb8(0.8f * kAmbient));
    // Pixel 2: cosine 0.5.
    EXPECT_EQ(image.pixels[6], linearToSrgb8(1.0f * (kAmbient + (1.0f - kAmbient) * 0.5f)));
    EXPECT_EQ(image.pixels[7], linearToSrgb8(0.5f * (kAmbient + (1.0f - kAmbient) * 0.5f)));
    // Pixel 3: background.
    EXPECT_EQ(image.pixels[9], linearToSrgb8(kBackground.x));
  }
}

TEST(Shading, LightBehindTheSurfaceLeavesAmbient) {
  const GBuffer g = fourPixels();
  const Image image = shadeGBuffer(g, {1, 1, 1, 1}, {glm::vec3(1.0f), glm::vec3(1.0f)}, glm::vec4(0, -1, 0, 0));
  EXPECT_EQ(image.pixels[0], linearToSrgb8(kAmbient));
}

// Two lights: the direct parts add up under their own masks, the ambient term counts once.
TEST(Shading, LightsAddUnderTheirOwnMasks) {
  const GBuffer g = fourPixels();
  const std::vector<glm::vec3> base = {glm::vec3(0.4f), glm::vec3(0.4f)};
  // Overhead (cosine 1 on pixel 0, 0.5 on pixel 2) and from +x (cosine 0 on pixel 0, sqrt(0.75) on pixel 2).
  const std::vector<glm::vec4> lights = {glm::vec4(0, 1, 0, 0), glm::vec4(1, 0, 0, 0)};
  const Image image = shadeGBuffer(g, {{1, 1, 1, 1}, {1, 1, 0, 1}}, base, lights);
  EXPECT_EQ(image.pixels[0], linearToSrgb8(0.4f * (kAmbient + (1.0f - kAmbient) * 1.0f)));
  EXPECT_EQ(image.pixels[3], linearToSrgb8(0.4f * (kAmbient + (1.0f - kAmbient) * 1.0f)));
  // Pixel 2 is lit by the first light only: the second's sqrt(0.75) is masked away.
  EXPECT_EQ(image.pixels[6], linearToSrgb8(0.4f * (kAmbient + (1.0f - kAmbient) * 0.5f)));
  const Image both = shadeGBuffer(g, {{1, 1, 1, 1}, {1, 1, 1, 1}}, base, lights);
  EXPECT_EQ(both.pixels[6], linearToSrgb8(0.4f * (kAmbient + (1.0f - kAmbient) * (0.5f + std::sqrt(0.75f)))));
  EXPECT_THROW(shadeGBuffer(g, {{1, 1, 1, 1}}, base, lights), std::invalid_argument);
  EXPECT_THROW(shadeGBuffer(g, std::vector<std::vector<uint8_t>>{}, base, std::vector<glm::vec4>{}), std::invalid_argument);
}

TEST(Shading, RejectsMismatchedInputs) {
  const GBuffer g = fourPixels();
  EXPECT_THROW(shadeGBuffer(g, {1, 1, 1}, {glm::vec3(1.0f), glm::vec3(1.0f)}, glm::vec4(0, 1, 0, 0)),
               std::invalid_argument);
  EXPECT_THROW(shadeGBuffer(g, {1, 1, 1, 1}, {glm::vec3(1.0f)}, glm::vec4(0, 1, 0, 0)), std::invalid_argument);
}

}  // namespace
}  // namespace sombra
