// allocateHugePages(): whole 2 MiB pages, aligned to them and zeroed, for any size.
#include <gtest/gtest.h>

#include <cstdint>
#include <cstring>

#include "sombra/util/huge_pages.hpp"

namespace sombra {
namespace {

TEST(HugePages, WholeAlignedZeroedPages) {
  constexpr size_t kPage = size_t{2} << 20;
  for (const size_t bytes : {size_t{0}, size_t{1}, kPage, kPage + 1}) {
    const HugePagesArray<uint8_t> a = allocateHugePagesArray<uint8_t>(bytes);
    ASSERT_NE(a.get(), nullptr);
    EXPECT_EQ(reinterpret_cast<uintptr_t>(a.get()) % kPage, 0u) << bytes;
    const size_t whole = (bytes == 0 ? 1 : (bytes + kPage - 1) / kPage) * kPage;
    size_t nonZero = 0;
    for (size_t i = 0; i < whole; ++i) nonZero += a[i] != 0;
    EXPECT_EQ(nonZero, 0u) << bytes;
    std::memset(a.get(), 0xAB, whole);  // every byte of the whole pages is the caller's
  }
}

}  // namespace
}  // namespace sombra
