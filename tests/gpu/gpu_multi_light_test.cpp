// Several lights in one frame (thesis Sec. 8.4): every precise method's mask of each of three
// lights matches the reference for that light as the exactness suite requires, equals the mask
// of a frame with that light alone bit for bit, and the shading adds the lights' contributions.
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include <glm/gtc/matrix_transform.hpp>
#include <gtest/gtest.h>

#include "gpu_test_renderer.hpp"
#include "sombra/gpu/stages.hpp"
#include "sombra/image/shading.hpp"
#include "sombra/reference/exact_referee.hpp"
#include "sombra/reference/reference_comparison.hpp"
#include "sombra/reference/scene_shading.hpp"
#include "sombra/scene/load.hpp"

namespace sombra {
namespace {

constexpr uint32_t kSize = 128;

// The scene's light, the same light turned 120 degrees about the vertical through the scene's
// centre and raised, and a directional light: three different shadows on every test scene.
std::vector<glm::vec4> threeLights(const Scene& scene) {
  const glm::vec3 centre = scene.bounds().center();
  const glm::vec3 first = glm::vec3(scene.light) / scene.light.w - centre;
  const glm::vec3 turned = glm::mat3(glm::rotate(glm::mat4(1.0f), glm::radians(120.0f), glm::vec3(0, 1, 0))) * first;
  return {scene.light, glm::vec4(centre + turned * glm::vec3(1.0f, 1.3f, 1.0f), 1.0f), glm::vec4(0.4f, 1.0f, 0.3f, 0.0f)};
}

float srgbToLinear(uint8_t value) {
  const float c = float(value) / 255.0f;
  return c <= 0.04045f ? c / 12.92f : std::pow((c + 0.055f) / 1.055f, 2.4f);
}

class GpuMultiLight : public ::testing::TestWithParam<std::string> {};

TEST_P(GpuMultiLight, EachLightExactAndShadingAddsThem) {
  gpu::Renderer& renderer = test::validatedRenderer();
  const std::string method = GetParam().substr(0, GetParam().find('+'));
  const gpu::MethodOptions options = test::singleFrame(method, GetParam() != method);
  for (const std::string spec : {"default", "cube-edge", "spheres:3x3:segments=16"}) {
    SCOPED_TRACE(spec);
    const Scene scene = loadScene(spec);
    const std::vector<glm::vec4> lights = threeLights(scene);
    const gpu::Rendering all = renderer.render(scene, kSize, kSize, options, gpu::FrameView{scene.camera, lights});
    ASSERT_EQ(all.masks.size(), lights.size());

    const ExactReferee referee(scene);
    double lightShadowMs = 0.0;
    std::vector<gpu::Rendering> alone;
    for (uint32_t l = 0; l < lights.size(); ++l) {
      SCOPED_TRACE("light " + std::to_string(l));
      const ReferenceComparison m = compareWithReference(referee, scene.camera, lights[l], all.gbuffer, all.masks[l]);
      uint64_t lit = 0, dark = 0;
      for (size_t i = 0; i < m.reference.size(); ++i)
        if (all.gbuffer.triangle[i] != GBuffer::kNoHit) (m.reference[i] ? lit : dark) += 1;
      std::printf("%s %s light %u: %llu lit, %llu dark, %llu differ, %llu elsewhere\n", GetParam().c_str(), spec.c_str(),
                  l, (unsigned long long)lit, (unsigned long long)dark, (unsigned long long)m.mask.differing,
                  (unsigned long long)m.elsewhere.size());
      EXPECT_GT(lit, 0u);
      EXPECT_GT(dark, 0u);
      EXPECT_TRUE(m.elsewhere.empty()) << "first at pixel " << (m.elsewhere.empty() ? 0 : m.elsewhere[0]);
      EXPECT_LT(double(m.mask.differingNearBoundary + m.differingBoundaryInPixel - m.differingOffOwnTriangle),
                0.0005 * double(m.mask.pixels));

      alone.push_back(renderer.render(scene, kSize, kSize, options, gpu::FrameView{scene.camera, {lights[l]}}));
      EXPECT_EQ(alone.back().masks.front(), all.masks[l]) << "the mask differs from a frame with this light alone";
      ASSERT_TRUE(all.stageMs.count(gpu::stage::shadowOfLight(l)));
      lightShadowMs += all.stageMs.at(gpu::stage::shadowOfLight(l));
    }
    EXPECT_FALSE(alone.front().stageMs.count(gpu::stage::shadowOfLight(0))) << "one light has no per-light stage";
    EXPECT_NEAR(lightShadowMs, all.stageMs.at(gpu::stage::kShadow), 1e-6 * all.stageMs.at(gpu::stage::kShadow) + 1e-9);

    // Shading: the GPU image is the CPU shading of the three masks, and its linear radiance is the
    // sum of the single-light frames' direct parts over one ambient term (up to 8-bit rounding,
    // where nothing is clamped).
    const Image cpu = shadeScene(scene, all.gbuffer, all.masks, lights);
    const std::vector<glm::vec3> base = triangleBaseColors(scene);
    uint64_t compared = 0, worst = 0;
    double worstSum = 0.0;
    for (size_t i = 0; i < all.gbuffer.triangle.size(); ++i) {
      for (int c = 0; c < 3; ++c) worst = std::max<uint64_t>(worst, std::abs(int(all.shaded.pixels[3 * i + c]) - int(cpu.pixels[3 * i + c])));
      const uint32_t t = all.gbuffer.triangle[i];
      if (t == GBuffer::kNoHit) continue;
      for (int c = 0; c < 3; ++c) {
        const double ambient = kAmbient * base[t][c];
        double sum = ambient;
        for (const gpu::Rendering& single : alone) sum += srgbToLinear(single.shaded.pixels[3 * i + c]) - ambient;
        if (sum > 0.95) continue;
        ++compared;
        worstSum = std::max(worstSum, std::abs(sum - srgbToLinear(all.shaded.pixels[3 * i + c])));
      }
    }
    EXPECT_LE(worst, 1u) << "GPU shading differs from shadeGBuffer of the three masks";
    EXPECT_GT(compared, 0u);
    EXPECT_LT(worstSum, 0.02) << "the shaded frame is not the sum of the single-light frames";
  }
  test::expectNoValidationErrors(renderer);
}

INSTANTIATE_TEST_SUITE_P(Methods, GpuMultiLight, ::testing::ValuesIn(test::methodVariants()),
                         [](const auto& info) { return test::variantTestName(info.param); });

}  // namespace
}  // namespace sombra
