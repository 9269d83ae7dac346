// compareWithReference must pass the referee's mask and catch every injected error, placing each in
// the right class: next to an image boundary, at a boundary inside the pixel, or elsewhere.
#include <cstdint>
#include <vector>

#include <gtest/gtest.h>

#include "sombra/reference/embree_scene.hpp"
#include "sombra/reference/exact_referee.hpp"
#include "sombra/reference/gbuffer.hpp"
#include "sombra/reference/reference_comparison.hpp"
#include "sombra/scene/load.hpp"

namespace sombra {
namespace {

constexpr uint32_t kWidth = 160;
constexpr uint32_t kHeight = 90;

struct Fixture {
  Scene scene = loadScene("default");
  ExactReferee referee{scene};
  GBuffer gbuffer = traceGBuffer(EmbreeScene(scene), scene, scene.camera, kWidth, kHeight);
  RefereeMasks decided = referee.decideImage(scene.camera, kWidth, kHeight, scene.light, gbuffer.triangle);
  std::vector<uint8_t> exact = decided.mask;
  std::vector<uint8_t> facing = decided.compared;

  // Whether pixel i and its 8 neighbours all face the light with one reference value.
  bool interior(uint32_t i) const {
    const int x = int(i % kWidth), y = int(i / kWidth);
    if (x == 0 || y == 0 || x + 1 == int(kWidth) || y + 1 == int(kHeight)) return false;
    for (int dy = -1; dy <= 1; ++dy)
      for (int dx = -1; dx <= 1; ++dx) {
        const size_t j = size_t(y + dy) * kWidth + size_t(x + dx);
        if (!facing[j] || exact[j] != exact[i]) return false;
      }
    return true;
  }
};

TEST(ReferenceComparison, TheExactMaskHasNoDifferences) {
  const Fixture f;
  const ReferenceComparison c = compareWithReference(f.referee, f.scene.camera, f.scene.light, f.gbuffer, f.exact);
  EXPECT_EQ(c.reference, f.exact);
  EXPECT_EQ(c.compared, f.facing);
  EXPECT_GT(c.comparedPixels, 0u);
  EXPECT_LE(c.comparedPixels, c.surfacePixels);
  EXPECT_EQ(c.mask.differing, 0u);
  EXPECT_EQ(c.differingBoundaryInPixel, 0u);
  EXPECT_TRUE(c.elsewhere.empty());
}

TEST(ReferenceComparison, FlippedInteriorPixelsAreErrorsElsewhere) {
  const Fixture f;
  std::vector<uint8_t> wrong = f.exact;
  std::vector<uint32_t> flipped;
  for (uint32_t i = 0; i < wrong.size() && flipped.size() < 5; i += 397)
    if (f.interior(i)) {
      wrong[i] ^= 1;
      flipped.push_back(i);
    }
  ASSERT_EQ(flipped.size(), 5u);
  const ReferenceComparison c = compareWithReference(f.referee, f.scene.camera, f.scene.light, f.gbuffer, wrong);
  EXPECT_EQ(c.mask.differing, 5u);
  EXPECT_EQ(c.mask.differingNearBoundary, 0u);
  EXPECT_EQ(c.elsewhere, flipped);
}

TEST(ReferenceComparison, PixelsFacingAwayFromTheLightAreNotCompared) {
  const Fixture f;
  std::vector<uint8_t> wrong = f.exact;
  uint64_t away = 0;
  for (size_t i = 0; i < wrong.size(); ++i)
    if (f.gbuffer.triangle[i] != GBuffer::kNoHit && !f.facing[i]) {
      wrong[i] = 0;
      ++away;
    }
  ASSERT_GT(away, 0u);
  const ReferenceComparison c = compareWithReference(f.referee, f.scene.camera, f.scene.light, f.gbuffer, wrong);
  EXPECT_EQ(c.mask.differing, 0u);
  EXPECT_EQ(c.comparedPixels + away, c.surfacePixels);
}

TEST(ReferenceComparison, ErrorsNextToAShadowBoundaryAreCountedThere) {
  const Fixture f;
  std::vector<uint8_t> wrong = f.exact;
  uint32_t flipped = 0;
  for (uint32_t i = kWidth; i + kWidth < wrong.size() && flipped < 3; ++i)
    if (f.facing[i] && f.facing[i + 1] && f.exact[i] != f.exact[i + 1]) {
      wrong[i] ^= 1;
      ++flipped;
      i += 7;
    }
  ASSERT_EQ(flipped, 3u);
  const ReferenceComparison c = compareWithReference(f.referee, f.scene.camera, f.scene.light, f.gbuffer, wrong);
  EXPECT_EQ(c.mask.differing, 3u);
  EXPECT_EQ(c.mask.differingNearBoundary, 3u);
  EXPECT_TRUE(c.elsewhere.empty());
}

TEST(ReferenceComparison, MismatchedSizesAreRejected) {
  const Fixture f;
  EXPECT_THROW(compareWithReference(f.referee, f.scene.camera, f.scene.light, f.gbuffer, std::vector<uint8_t>(3, 1)),
               std::invalid_argument);
}

}  // namespace
}  // namespace sombra
