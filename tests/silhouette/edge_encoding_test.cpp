// Alg. 14 encoding: every multiplicity of the range and instance IDs up to the largest that fits.
#include <gtest/gtest.h>

#include "sombra/silhouette/encoding.hpp"

namespace sombra {
namespace {

TEST(Encoding, BitsCoverPlusMinusMaxOpposite) {
  EXPECT_EQ(bitsPerMultiplicity(1), 2u);
  EXPECT_EQ(bitsPerMultiplicity(2), 3u);
  EXPECT_EQ(bitsPerMultiplicity(3), 3u);
  EXPECT_EQ(bitsPerMultiplicity(4), 4u);
  EXPECT_EQ(bitsPerMultiplicity(128), 9u);
}

TEST(Encoding, RoundTripsEveryMultiplicityAndLargeIds) {
  for (uint32_t maxOpposite = 1; maxOpposite <= 300; ++maxOpposite) {
    const uint32_t bpm = bitsPerMultiplicity(maxOpposite);
    const uint32_t largestId = (1u << (32 - bpm)) - 1u;
    for (const uint32_t id : {0u, 1u, 12345u, largestId / 2, largestId}) {
      for (int m = -static_cast<int>(maxOpposite); m <= static_cast<int>(maxOpposite); ++m) {
        const uint32_t encoded = encodeEdge(id, m, bpm);
        ASSERT_EQ(decodeInstance(encoded, bpm), id) << "max-opposite " << maxOpposite << " m " << m;
        ASSERT_EQ(decodeMultiplicity(encoded, bpm), m) << "max-opposite " << maxOpposite << " id " << id;
      }
    }
  }
}

TEST(Encoding, AscendingIdsGiveAscendingValues) {
  const uint32_t bpm = bitsPerMultiplicity(2);
  EXPECT_LT(encodeEdge(7, 2, bpm), encodeEdge(8, -2, bpm));
  EXPECT_LT(encodeEdge(7, -1, bpm), encodeEdge(8, 1, bpm));
}

}  // namespace
}  // namespace sombra
