// The octree groups' ID blocks (id_blocks.hpp): every list round-trips through the encoder and
// both decoders, whatever its deltas' widths and length.
#include <gtest/gtest.h>

#include <cstdint>
#include <random>
#include <vector>

#include "sombra/octree/id_blocks.hpp"

namespace sombra {
namespace {

std::vector<uint32_t> decodeAll(const std::vector<uint8_t>& bytes, uint32_t count, const uint8_t** end = nullptr) {
  std::vector<uint32_t> ids;
  const uint8_t* stop = forEachGroupId(bytes.data(), count, [&](uint32_t id) { ids.push_back(id); });
  if (end) *end = stop;
  return ids;
}

void expectRoundTrip(const std::vector<uint32_t>& ids) {
  std::vector<uint8_t> bytes;
  appendIdBlocks(ids, bytes);
  const size_t encoded = bytes.size();
  bytes.resize(encoded + kIdReadAhead, 0xFF);  // the padding may hold anything
  const uint8_t* end = nullptr;
  EXPECT_EQ(decodeAll(bytes, uint32_t(ids.size()), &end), ids);
  EXPECT_EQ(end, bytes.data() + encoded);
  GroupIdReader reader(bytes.data(), uint32_t(ids.size()));
  for (const uint32_t id : ids) {
    ASSERT_GT(reader.remaining(), 0u);
    EXPECT_EQ(reader.next(), id);
  }
  EXPECT_EQ(reader.remaining(), 0u);
}

TEST(IdBlocks, ListsOfEveryShapeRoundTrip) {
  expectRoundTrip({0});
  expectRoundTrip({UINT32_MAX - 1});                    // a first delta of 32 bits
  expectRoundTrip({0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16});  // width 0, a second block
  expectRoundTrip({5, 0x80000000u, 0xFFFFFFF0u});       // widths up to 31 bits
  std::mt19937 rng(7);
  for (const uint32_t spread : {1u, 3u, 200u, 70000u, 1u << 26}) {
    for (const uint32_t count : {15u, 16u, 17u, 1000u}) {
      std::vector<uint32_t> ids;
      uint32_t id = rng() % spread;
      for (uint32_t k = 0; k < count; ++k, id += 1 + rng() % spread) ids.push_back(id);
      expectRoundTrip(ids);
    }
  }
}

TEST(IdBlocks, ABlockIsItsWidthThenItsDeltasPacked) {
  std::vector<uint8_t> bytes;
  appendIdBlocks({2, 3, 10}, bytes);  // deltas 2, 0, 6: width 3, 9 bits
  ASSERT_EQ(bytes.size(), 3u);
  EXPECT_EQ(bytes[0], 3);
  EXPECT_EQ(bytes[1], 0b10'000'010);  // 2, 0 and the low two bits of 6
  EXPECT_EQ(bytes[2], 0b1);
}

}  // namespace
}  // namespace sombra
