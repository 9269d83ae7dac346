// CAD coordinates: a scene, its camera and light moved together far from the origin (by 2^14,
// 2^17 and 2^20 on every axis, onto float values exactly) render the same G-buffer and masks with
// every precise method, bit for bit, and the same as at the origin up to rounding at shadow
// boundaries and object outlines.
#include <cmath>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "gpu_test_renderer.hpp"
#include "sombra/image/mask_metrics.hpp"
#include "sombra/scene/procedural.hpp"

namespace sombra {
namespace {

constexpr uint32_t kSize = 64;
// Multiples of 1/8 stay exact up to 2^21, beyond the largest translation plus the scene.
constexpr float kGrid = 0.125f;

glm::vec3 snap(const glm::vec3& p) { return glm::round(p / kGrid) * kGrid; }

// The default scene 8 times larger with every point on the 1/8 grid.
Scene gridScene() {
  Scene s = makeProceduralScene("default");
  for (glm::vec3& p : s.positions) p = snap(8.0f * p);
  s.camera.position = snap(8.0f * s.camera.position);
  s.light = glm::vec4(snap(8.0f * glm::vec3(s.light)), 1.0f);
  return s;
}

Scene translated(Scene s, float t) {
  const glm::vec3 offset(t);
  for (glm::vec3& p : s.positions) p += offset;
  s.camera.position += offset;
  s.light += glm::vec4(offset, 0.0f);
  return s;
}

class GpuFarFromOrigin : public ::testing::TestWithParam<std::string> {};

TEST_P(GpuFarFromOrigin, TranslationChangesNothing) {
  gpu::Renderer& renderer = test::validatedRenderer();
  const std::string method = GetParam().substr(0, GetParam().find('+'));
  const gpu::MethodOptions options = test::singleFrame(method, GetParam() != method);
  const Scene base = gridScene();
  const gpu::Rendering atOrigin = renderer.render(base, kSize, kSize, options);
  uint64_t shadowed = 0;
  for (const uint8_t m : atOrigin.masks.front()) shadowed += m == 0;
  ASSERT_GT(shadowed, 50u);
  std::vector<uint8_t> first;
  std::vector<uint32_t> firstTriangles;
  for (const float t : {16384.0f, 131072.0f, 1048576.0f}) {
    SCOPED_TRACE(t);
    const Scene far = translated(base, t);
    ASSERT_EQ(far.positions[7] - glm::vec3(t), base.positions[7]);
    const gpu::Rendering r = renderer.render(far, kSize, kSize, options);
    if (first.empty()) {
      first = r.masks.front();
      firstTriangles = r.gbuffer.triangle;
      // Against the origin, where the same triangle is seen: rounding moves shadow boundaries
      // only, and object outlines by a pixel at most.
      std::vector<uint8_t> sameSurface = first;
      uint64_t otherSurface = 0;
      for (size_t i = 0; i < first.size(); ++i)
        if (r.gbuffer.triangle[i] != atOrigin.gbuffer.triangle[i]) {
          sameSurface[i] = atOrigin.masks.front()[i];
          ++otherSurface;
        }
      EXPECT_LE(otherSurface, kSize * kSize / 100u);
      const MaskComparison d = compareMasks(kSize, kSize, atOrigin.masks.front(), sameSurface);
      EXPECT_EQ(d.differing, d.differingNearBoundary) << "pixels differ away from a boundary";
      EXPECT_LE(d.differing, kSize * kSize / 200u);
      continue;
    }
    uint64_t otherTriangle = 0;
    for (size_t i = 0; i < firstTriangles.size(); ++i) otherTriangle += r.gbuffer.triangle[i] != firstTriangles[i];
    EXPECT_EQ(otherTriangle, 0u) << "pixels that see another triangle";
    EXPECT_EQ(compareMasks(kSize, kSize, r.masks.front(), first).differing, 0u);
  }
  test::expectNoValidationErrors(renderer);
}

INSTANTIATE_TEST_SUITE_P(Methods, GpuFarFromOrigin, ::testing::ValuesIn(test::methodVariants()),
                         [](const auto& info) { return test::variantTestName(info.param); });

}  // namespace
}  // namespace sombra
