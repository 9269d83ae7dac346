// Eq. 4.5 coverage scores on small masks whose unmarked pixels are counted by hand.
#include "sombra/image/coverage_score.hpp"

#include <stdexcept>

#include <gtest/gtest.h>

namespace sombra {
namespace {

// 8x8: columns 0-3 lit, 4-7 shadow.
std::vector<uint8_t> halfLit() {
  std::vector<uint8_t> m(64);
  for (uint32_t y = 0; y < 8; ++y)
    for (uint32_t x = 0; x < 8; ++x) m[y * 8 + x] = x < 4;
  return m;
}

TEST(CoverageScore, EqualMasksScoreOne) {
  const CoverageScores s = coverageScores(8, 8, halfLit(), halfLit());
  EXPECT_EQ(s.lit, 1.0);
  EXPECT_EQ(s.dark, 1.0);
  EXPECT_EQ(s.litPixels, 32u);
  EXPECT_EQ(s.darkPixels, 32u);
}

TEST(CoverageScore, BoundaryPixelsAreBlurredAway) {
  // The boundary moved by one column (a precise method's rasterization difference): no 3x3
  // window has more than three of its pixels changed.
  std::vector<uint8_t> other = halfLit();
  for (uint32_t y = 0; y < 8; ++y) other[y * 8 + 4] = 1;
  const CoverageScores s = coverageScores(8, 8, halfLit(), other);
  EXPECT_EQ(s.litUnmarked + s.darkUnmarked, 0u);
}

TEST(CoverageScore, WideErrorsAreUnmarkedAndWeighted) {
  // Columns 4-5 lit in the other mask: column 4's windows (columns 3-5) differ in 6 of 9 pixels,
  // column 5's (4-6) in 6 of 9, column 6's (5-7) in 3: 16 dark pixels unmarked; on the lit side
  // column 3 (2-4) differs in 3 of 9, none unmarked.
  std::vector<uint8_t> other = halfLit();
  for (uint32_t y = 0; y < 8; ++y) other[y * 8 + 4] = other[y * 8 + 5] = 1;
  const CoverageScores s = coverageScores(8, 8, halfLit(), other);
  EXPECT_EQ(s.darkUnmarked, 16u);
  EXPECT_EQ(s.litUnmarked, 0u);
  EXPECT_DOUBLE_EQ(s.dark, 1.0 - 15.0 * 16.0 / 32.0);
  EXPECT_EQ(s.lit, 1.0);
}

TEST(CoverageScore, OnlyCountedPixelsFormRegions) {
  std::vector<uint8_t> counted(64, 0);
  counted[0] = 1;
  const CoverageScores s = coverageScores(8, 8, halfLit(), halfLit(), counted);
  EXPECT_EQ(s.litPixels, 1u);
  EXPECT_EQ(s.darkPixels, 0u);
  EXPECT_EQ(s.dark, 1.0);
}

TEST(CoverageScore, RejectsBadSizesAndValues) {
  EXPECT_THROW(coverageScores(8, 7, halfLit(), halfLit()), std::invalid_argument);
  std::vector<uint8_t> bad = halfLit();
  bad[3] = 255;
  EXPECT_THROW(coverageScores(8, 8, halfLit(), bad), std::invalid_argument);
}

}  // namespace
}  // namespace sombra
