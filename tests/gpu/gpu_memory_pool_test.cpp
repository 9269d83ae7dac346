// The context's device-memory pool (gpu/src/memory_pool.hpp) on a validated device: buffers and
// images share a few blocks at the alignment their requirements ask for, images keep whole
// granularity pages to themselves, freed ranges are reused and merged, large resources get memory
// of their own, and a block goes when it empties. White-box: it includes gpu/src.
#include <algorithm>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <vector>

#include <gtest/gtest.h>

#include "context.hpp"
#include "memory_pool.hpp"

namespace sombra::gpu {
namespace {

constexpr vk::DeviceSize kMiB = vk::DeviceSize(1) << 20;

Context& validatedContext() {
  setenv("XDG_RUNTIME_DIR", "/tmp/sombra-runtime", 0);
  std::filesystem::create_directories(std::getenv("XDG_RUNTIME_DIR"));
  static Context context(DeviceOptions{"", true, {}});
  return context;
}

void expectNoValidationErrors(const Context& context) {
  std::string messages;
  for (const auto& m : context.validationMessages()) messages += m + "\n";
  EXPECT_EQ(context.validationErrors(), 0u) << messages;
}

// A buffer or an image with its range (declared first: it returns after the resource is gone).
struct Bound {
  MemoryAllocation memory;
  vk::raii::Buffer buffer{nullptr};
  vk::raii::Image image{nullptr};
};

Bound bufferIn(MemoryPool& pool, const Context& context, vk::DeviceSize size, vk::BufferUsageFlags usage,
               vk::MemoryPropertyFlags properties = vk::MemoryPropertyFlagBits::eDeviceLocal) {
  Bound b;
  b.buffer = vk::raii::Buffer(context.device(), vk::BufferCreateInfo({}, size, usage));
  b.memory = pool.bind(b.buffer, properties);
  return b;
}

Bound imageIn(MemoryPool& pool, const Context& context, uint32_t side) {
  Bound b;
  b.image = vk::raii::Image(context.device(),
                            vk::ImageCreateInfo({}, vk::ImageType::e2D, vk::Format::eR8G8B8A8Unorm, vk::Extent3D(side, side, 1),
                                                1, 1, vk::SampleCountFlagBits::e1, vk::ImageTiling::eOptimal,
                                                vk::ImageUsageFlagBits::eStorage | vk::ImageUsageFlagBits::eTransferDst));
  b.memory = pool.bind(b.image, vk::MemoryPropertyFlagBits::eDeviceLocal);
  return b;
}

vk::MemoryRequirements requirements(const Bound& b) {
  return *b.buffer ? b.buffer.getMemoryRequirements() : b.image.getMemoryRequirements();
}

// [first, last] pages of `page` bytes that a resource's bytes touch.
std::pair<vk::DeviceSize, vk::DeviceSize> pages(const Bound& b, vk::DeviceSize page) {
  return {b.memory.offset() / page, (b.memory.offset() + b.memory.size() - 1) / page};
}

TEST(GpuMemoryPool, BuffersShareABlockAtTheirAlignment) {
  const Context& context = validatedContext();
  MemoryPool pool(context.device(), context.physicalDevice(), false, context.name());
  std::vector<Bound> buffers;
  // Odd sizes, so that only the alignment keeps the next buffer's start where it must be.
  for (const vk::DeviceSize size : {4, 12, 1000, 3, 65536 + 4, 20})
    for (const auto usage : {vk::BufferUsageFlagBits::eStorageBuffer, vk::BufferUsageFlagBits::eUniformBuffer,
                             vk::BufferUsageFlagBits::eVertexBuffer})
      buffers.push_back(bufferIn(pool, context, size, usage));
  EXPECT_EQ(pool.blockCount(), 1u);
  const uint32_t type = buffers.front().memory.memoryType();
  EXPECT_EQ(pool.blockBytes(), pool.preferredBlockSize(type) / 8);
  for (const Bound& b : buffers) {
    EXPECT_EQ(b.memory.memory(), buffers.front().memory.memory());
    EXPECT_FALSE(b.memory.dedicated());
    EXPECT_EQ(b.memory.offset() % requirements(b).alignment, 0u) << "size " << b.memory.size();
    EXPECT_EQ(b.memory.size(), requirements(b).size);
  }
  // No two ranges overlap.
  std::vector<std::pair<vk::DeviceSize, vk::DeviceSize>> ranges;
  for (const Bound& b : buffers) ranges.emplace_back(b.memory.offset(), b.memory.offset() + b.memory.size());
  std::sort(ranges.begin(), ranges.end());
  for (size_t i = 1; i < ranges.size(); ++i) EXPECT_LE(ranges[i - 1].second, ranges[i].first);
  buffers.clear();
  EXPECT_EQ(pool.blockCount(), 0u) << "an empty block is freed";
  EXPECT_EQ(pool.blockBytes(), 0u);
  expectNoValidationErrors(context);
}

TEST(GpuMemoryPool, ImagesTakeWholeGranularityPages) {
  const Context& context = validatedContext();
  // A coarse page, so that the placement shows on devices whose granularity is 1 (lavapipe).
  constexpr vk::DeviceSize kPage = 64 * 1024;
  MemoryPool pool(context.device(), context.physicalDevice(), false, context.name(), kPage);
  ASSERT_EQ(pool.imagePage() % kPage, 0u);
  const vk::DeviceSize page = pool.imagePage();
  std::vector<Bound> resources;
  // Buffers and images interleaved, images of sizes that are no multiple of the page.
  for (int i = 0; i < 4; ++i) {
    resources.push_back(bufferIn(pool, context, 100 + 8 * i, vk::BufferUsageFlagBits::eStorageBuffer));
    resources.push_back(imageIn(pool, context, 37 + 8 * i));
    resources.push_back(bufferIn(pool, context, 52, vk::BufferUsageFlagBits::eStorageBuffer));
  }
  ASSERT_EQ(pool.blockCount(), 1u);
  for (const Bound& image : resources) {
    if (!*image.image) continue;
    EXPECT_EQ(image.memory.offset() % page, 0u);
    EXPECT_EQ(image.memory.offset() % requirements(image).alignment, 0u);
    const auto [first, last] = pages(image, page);
    for (const Bound& buffer : resources) {
      if (!*buffer.buffer) continue;
      const auto [bufferFirst, bufferLast] = pages(buffer, page);
      EXPECT_TRUE(bufferLast < first || bufferFirst > last)
          << "buffer at " << buffer.memory.offset() << " shares a page with the image at " << image.memory.offset();
    }
  }
  expectNoValidationErrors(context);
}

TEST(GpuMemoryPool, FreedRangesAreReusedAndMerged) {
  const Context& context = validatedContext();
  MemoryPool pool(context.device(), context.physicalDevice(), false, context.name());
  const auto usage = vk::BufferUsageFlagBits::eStorageBuffer;
  constexpr vk::DeviceSize kSize = 4096;
  std::vector<Bound> buffers;
  for (int i = 0; i < 6; ++i) buffers.push_back(bufferIn(pool, context, kSize, usage));
  std::vector<vk::DeviceSize> offsets;
  for (const Bound& b : buffers) offsets.push_back(b.memory.offset());
  for (int i = 1; i < 6; ++i) ASSERT_EQ(offsets[i], offsets[i - 1] + kSize);

  buffers[1] = Bound();
  Bound reused = bufferIn(pool, context, kSize, usage);
  EXPECT_EQ(reused.memory.offset(), offsets[1]) << "the freed range is the first that fits";

  // Neighbours freed become one range that holds both: merged with the range before (1 then 2)
  // and with the range after (4 then 3).
  reused = Bound();
  buffers[2] = Bound();
  buffers[4] = Bound();
  buffers[3] = Bound();
  Bound first = bufferIn(pool, context, 2 * kSize, usage);
  Bound second = bufferIn(pool, context, 2 * kSize, usage);
  EXPECT_EQ(first.memory.offset(), offsets[1]);
  EXPECT_EQ(second.memory.offset(), offsets[3]);
  EXPECT_EQ(pool.blockCount(), 1u);
  expectNoValidationErrors(context);
}

TEST(GpuMemoryPool, LargeResourcesAreDedicatedAndBlocksGrow) {
  const Context& context = validatedContext();
  MemoryPool pool(context.device(), context.physicalDevice(), false, context.name());
  const auto usage = vk::BufferUsageFlagBits::eTransferDst;  // no storage: beyond maxStorageBufferRange
  Bound small = bufferIn(pool, context, 256, usage);
  const uint32_t type = small.memory.memoryType();
  const vk::DeviceSize preferred = pool.preferredBlockSize(type);
  const vk::DeviceSize first = preferred / 8;
  ASSERT_EQ(pool.blockBytes(), first);

  Bound large = bufferIn(pool, context, preferred / 2 + 4096, usage);
  EXPECT_TRUE(large.memory.dedicated());
  EXPECT_EQ(large.memory.offset(), 0u);
  EXPECT_EQ(pool.blockCount(), 2u);
  EXPECT_EQ(pool.blockBytes(), first + requirements(large).size);

  // What no longer fits the first block opens a second of twice its size.
  Bound filler = bufferIn(pool, context, first, usage);
  EXPECT_FALSE(filler.memory.dedicated());
  EXPECT_NE(filler.memory.memory(), small.memory.memory());
  EXPECT_EQ(pool.blockBytes(), first + requirements(large).size + 2 * first);

  large = Bound();
  EXPECT_EQ(pool.blockCount(), 2u) << "the dedicated allocation goes with its buffer";
  filler = Bound();
  EXPECT_EQ(pool.blockBytes(), first);
  small = Bound();
  EXPECT_EQ(pool.blockCount(), 0u);
  expectNoValidationErrors(context);
}

TEST(GpuMemoryPool, MappedPointersAreTheDevicesRanges) {
  // Host-visible buffers in one block: what the host writes through one buffer's pointer is what
  // the device copies from that buffer into another, whose pointer reads it back.
  const Context& context = validatedContext();
  constexpr uint32_t kWords = 1000;
  std::vector<Buffer> buffers;
  for (int i = 0; i < 3; ++i)
    buffers.push_back(context.createBuffer(kWords * sizeof(uint32_t),
                                           vk::BufferUsageFlagBits::eTransferSrc | vk::BufferUsageFlagBits::eTransferDst,
                                           Memory::HostVisible));
  ASSERT_EQ(buffers[0].memory.memory(), buffers[2].memory.memory());
  for (int i = 0; i < 3; ++i) {
    ASSERT_NE(buffers[i].mapped, nullptr);
    std::vector<uint32_t> words(kWords);
    for (uint32_t w = 0; w < kWords; ++w) words[w] = 1000u * i + w;
    std::memcpy(buffers[i].mapped, words.data(), sizeof(uint32_t) * kWords);
  }
  context.submitAndWait([&](vk::CommandBuffer cmd) {
    cmd.copyBuffer(*buffers[0].buffer, *buffers[2].buffer, vk::BufferCopy(0, 0, kWords * sizeof(uint32_t)));
  });
  const auto* copied = static_cast<const uint32_t*>(buffers[2].mapped);
  const auto* middle = static_cast<const uint32_t*>(buffers[1].mapped);
  for (uint32_t w = 0; w < kWords; ++w) {
    ASSERT_EQ(copied[w], w);
    ASSERT_EQ(middle[w], 1000u + w) << "the copy stays in its own range";
  }
  // Context resources: memoryBytes() figures are the resources' own sizes, never the blocks'.
  const Image image = context.createImage(64, 48, vk::Format::eR8G8B8A8Unorm, vk::ImageUsageFlagBits::eStorage,
                                          vk::ImageAspectFlagBits::eColor);
  EXPECT_EQ(image.bytes, image.image.getMemoryRequirements().size);
  EXPECT_EQ(buffers[0].size, kWords * sizeof(uint32_t));
  EXPECT_GT(context.memoryPool().blockBytes(), image.bytes + 3 * buffers[0].size);
  expectNoValidationErrors(context);
}

}  // namespace
}  // namespace sombra::gpu
