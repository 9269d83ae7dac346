// Mask comparison counts and difference images on tiny masks whose answers are counted by hand.
#include "sombra/image/mask_metrics.hpp"

#include <gtest/gtest.h>

namespace sombra {
namespace {

// 5x4 reference: a 2x2 shadow (0) at columns 1-2, rows 1-2.
const std::vector<uint8_t> kReference = {
    1, 1, 1, 1, 1,  //
    1, 0, 0, 1, 1,  //
    1, 0, 0, 1, 1,  //
    1, 1, 1, 1, 1,  //
};

TEST(MaskMetrics, IdenticalMasksDifferNowhere) {
  const MaskComparison c = compareMasks(5, 4, kReference, kReference);
  EXPECT_EQ(c.pixels, 20u);
  EXPECT_EQ(c.differing, 0u);
  EXPECT_EQ(c.missingShadow, 0u);
  EXPECT_EQ(c.extraShadow, 0u);
  EXPECT_EQ(c.differingNearBoundary, 0u);
}

TEST(MaskMetrics, CountsMissingExtraAndNearBoundary) {
  std::vector<uint8_t> other = kReference;
  other[1 * 5 + 1] = 1;  // missing shadow inside the square: next to its boundary
  other[0 * 5 + 0] = 0;  // extra shadow at the corner: its 3x3 window holds shadow (1,1)
  other[3 * 5 + 4] = 0;  // extra shadow far from the square: window (3..4, 2..3) all lit
  other[0 * 5 + 4] = 0;  // extra shadow far from the square
  const MaskComparison c = compareMasks(5, 4, kReference, other);
  EXPECT_EQ(c.pixels, 20u);
  EXPECT_EQ(c.differing, 4u);
  EXPECT_EQ(c.missingShadow, 1u);
  EXPECT_EQ(c.extraShadow, 3u);
  EXPECT_EQ(c.differingNearBoundary, 2u);
}

TEST(MaskMetrics, EveryPixelOfATinyShadowIsNearItsBoundary) {
  const std::vector<uint8_t> reference = {1, 1, 1, 0, 1, 1, 1, 1, 1};  // 3x3, shadow at (0, 1)
  const std::vector<uint8_t> allLit(9, 1), allShadow(9, 0);
  const MaskComparison lit = compareMasks(3, 3, reference, allLit);
  EXPECT_EQ(lit.differing, 1u);
  EXPECT_EQ(lit.missingShadow, 1u);
  EXPECT_EQ(lit.differingNearBoundary, 1u);
  const MaskComparison shadow = compareMasks(3, 3, reference, allShadow);
  EXPECT_EQ(shadow.differing, 8u);
  EXPECT_EQ(shadow.extraShadow, 8u);
  // Column 2 is two steps from the shadowed pixel: (2,0), (2,1), (2,2) are not near.
  EXPECT_EQ(shadow.differingNearBoundary, 5u);
}

TEST(MaskMetrics, DifferenceImageColours) {
  std::vector<uint8_t> other = kReference;
  other[1 * 5 + 1] = 1;  // missing
  other[0] = 0;          // extra
  const Image image = maskDifferenceImage(5, 4, kReference, other);
  ASSERT_EQ(image.channels, 3u);
  ASSERT_EQ(image.pixels.size(), 60u);
  const auto rgb = [&](size_t i) {
    return std::vector<uint8_t>(image.pixels.begin() + 3 * i, image.pixels.begin() + 3 * i + 3);
  };
  EXPECT_EQ(rgb(0), (std::vector<uint8_t>{0, 255, 0}));
  EXPECT_EQ(rgb(6), (std::vector<uint8_t>{255, 0, 0}));
  EXPECT_EQ(rgb(7), (std::vector<uint8_t>{64, 64, 64}));
  EXPECT_EQ(rgb(19), (std::vector<uint8_t>{192, 192, 192}));
}

TEST(MaskMetrics, SizeMismatchIsRejected) {
  EXPECT_THROW(compareMasks(5, 4, kReference, std::vector<uint8_t>(19, 1)), std::invalid_argument);
  EXPECT_THROW(maskDifferenceImage(4, 4, kReference, kReference), std::invalid_argument);
}

TEST(MaskMetrics, ChecksumSeparatesMasks) {
  std::vector<uint8_t> other = kReference;
  EXPECT_EQ(maskChecksum(other), maskChecksum(kReference));
  other[7] = 1;
  EXPECT_NE(maskChecksum(other), maskChecksum(kReference));
  EXPECT_EQ(maskChecksum({}), 0xcbf29ce484222325ull);
}

}  // namespace
}  // namespace sombra
