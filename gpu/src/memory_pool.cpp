#include "memory_pool.hpp"

#include <algorithm>
#include <iterator>
#include <numeric>
#include <optional>
#include <stdexcept>
#include <utility>

#include <fmt/format.h>

namespace sombra::gpu {

struct MemoryBlock {
  vk::raii::DeviceMemory memory{nullptr};
  uint32_t type = 0;
  vk::DeviceSize size = 0;
  bool dedicated = false;
  std::byte* mapped = nullptr;
  std::map<vk::DeviceSize, vk::DeviceSize> free;  // offset -> length: disjoint and never adjacent
  uint32_t allocations = 0;
};

namespace {

constexpr vk::DeviceSize kMiB = vk::DeviceSize(1) << 20;
constexpr vk::DeviceSize kPreferredBlock = 256 * kMiB;
constexpr vk::DeviceSize kSmallHeap = 1024 * kMiB;
constexpr vk::DeviceSize kFirstBlockShare = 8;  // a type's first block is this fraction of the preferred size

vk::DeviceSize roundUp(vk::DeviceSize value, vk::DeviceSize multiple) {
  return (value + multiple - 1) / multiple * multiple;
}

// The lowest offset in `block`'s free ranges where `length` bytes at a multiple of `alignment`
// fit, taken out of the free list; none when no range holds them.
std::optional<vk::DeviceSize> take(MemoryBlock& block, vk::DeviceSize alignment, vk::DeviceSize length) {
  for (auto range = block.free.begin(); range != block.free.end(); ++range) {
    const auto [first, size] = *range;
    const vk::DeviceSize start = roundUp(first, alignment);
    if (start + length > first + size) continue;
    block.free.erase(range);
    if (start > first) block.free.emplace(first, start - first);
    if (start + length < first + size) block.free.emplace(start + length, first + size - start - length);
    return start;
  }
  return std::nullopt;
}

bool outOfMemory(const vk::SystemError& e) {
  return e.code() == vk::Result::eErrorOutOfDeviceMemory || e.code() == vk::Result::eErrorOutOfHostMemory;
}

}  // namespace

MemoryAllocation::MemoryAllocation(MemoryAllocation&& other) noexcept
    : pool_(other.pool_), block_(std::exchange(other.block_, nullptr)), offset_(other.offset_), size_(other.size_),
      reserved_(other.reserved_) {}

MemoryAllocation& MemoryAllocation::operator=(MemoryAllocation&& other) noexcept {
  if (this != &other) {
    release();
    pool_ = other.pool_;
    block_ = std::exchange(other.block_, nullptr);
    offset_ = other.offset_;
    size_ = other.size_;
    reserved_ = other.reserved_;
  }
  return *this;
}

MemoryAllocation::~MemoryAllocation() { release(); }

void MemoryAllocation::release() {
  if (block_) pool_->free(std::exchange(block_, nullptr), offset_, reserved_);
}

vk::DeviceMemory MemoryAllocation::memory() const { return *block_->memory; }
uint32_t MemoryAllocation::memoryType() const { return block_->type; }
bool MemoryAllocation::dedicated() const { return block_->dedicated; }
void* MemoryAllocation::mapped() const { return block_->mapped ? block_->mapped + offset_ : nullptr; }

MemoryPool::MemoryPool(const vk::raii::Device& device, const vk::raii::PhysicalDevice& physical, bool deviceAddress,
                       std::string deviceName, vk::DeviceSize imagePage)
    : device_(device),
      properties_(physical.getMemoryProperties()),
      granularity_(std::lcm(std::max<vk::DeviceSize>(physical.getProperties().limits.bufferImageGranularity, 1),
                            std::max<vk::DeviceSize>(imagePage, 1))),
      deviceAddress_(deviceAddress),
      deviceName_(std::move(deviceName)) {}

MemoryPool::~MemoryPool() = default;

uint64_t MemoryPool::blockBytes() const {
  uint64_t bytes = 0;
  for (const auto& block : blocks_) bytes += block->size;
  return bytes;
}

vk::DeviceSize MemoryPool::preferredBlockSize(uint32_t memoryType) const {
  const vk::DeviceSize heap = properties_.memoryHeaps[properties_.memoryTypes[memoryType].heapIndex].size;
  return heap <= kSmallHeap ? heap / 8 : kPreferredBlock;
}

uint32_t MemoryPool::memoryType(uint32_t typeBits, vk::MemoryPropertyFlags properties) const {
  for (uint32_t i = 0; i < properties_.memoryTypeCount; ++i)
    if ((typeBits & (1u << i)) && (properties_.memoryTypes[i].propertyFlags & properties) == properties) return i;
  throw std::runtime_error(fmt::format("{} has no memory type with {}", deviceName_, vk::to_string(properties)));
}

MemoryAllocation MemoryPool::bind(const vk::raii::Buffer& buffer, vk::MemoryPropertyFlags properties) {
  const auto chain = device_.getBufferMemoryRequirements2<vk::MemoryRequirements2, vk::MemoryDedicatedRequirements>(
      vk::BufferMemoryRequirementsInfo2(*buffer));
  const auto& dedicated = chain.get<vk::MemoryDedicatedRequirements>();
  Request request;
  request.requirements = chain.get<vk::MemoryRequirements2>().memoryRequirements;
  request.dedicated = dedicated.prefersDedicatedAllocation || dedicated.requiresDedicatedAllocation;
  request.buffer = *buffer;
  MemoryAllocation allocation = allocate(request, properties);
  buffer.bindMemory(allocation.memory(), allocation.offset());
  return allocation;
}

MemoryAllocation MemoryPool::bind(const vk::raii::Image& image, vk::MemoryPropertyFlags properties) {
  const auto chain = device_.getImageMemoryRequirements2<vk::MemoryRequirements2, vk::MemoryDedicatedRequirements>(
      vk::ImageMemoryRequirementsInfo2(*image));
  const auto& dedicated = chain.get<vk::MemoryDedicatedRequirements>();
  Request request;
  request.requirements = chain.get<vk::MemoryRequirements2>().memoryRequirements;
  request.dedicated = dedicated.prefersDedicatedAllocation || dedicated.requiresDedicatedAllocation;
  request.optimalTiling = true;  // Context::createImage makes only optimal-tiling images
  request.image = *image;
  MemoryAllocation allocation = allocate(request, properties);
  image.bindMemory(allocation.memory(), allocation.offset());
  return allocation;
}

MemoryAllocation MemoryPool::allocate(const Request& request, vk::MemoryPropertyFlags properties) {
  const uint32_t type = memoryType(request.requirements.memoryTypeBits, properties);
  vk::DeviceSize alignment = std::max<vk::DeviceSize>(request.requirements.alignment, 1);
  vk::DeviceSize length = std::max<vk::DeviceSize>(request.requirements.size, 1);
  if (request.optimalTiling) {
    alignment = std::lcm(alignment, granularity_);
    length = roundUp(length, granularity_);
  }
  MemoryAllocation allocation;
  allocation.pool_ = this;
  allocation.size_ = request.requirements.size;
  const auto place = [&](MemoryBlock& block, vk::DeviceSize offset, vk::DeviceSize reserved) {
    ++block.allocations;
    allocation.block_ = &block;
    allocation.offset_ = offset;
    allocation.reserved_ = reserved;
    return std::move(allocation);
  };
  const auto dedicated = [&] {
    return place(createBlock(type, request.requirements.size, true, &request), 0, request.requirements.size);
  };

  const vk::DeviceSize preferred = preferredBlockSize(type);
  if (request.dedicated || length > preferred / 2) return dedicated();
  vk::DeviceSize largest = 0;
  for (const auto& block : blocks_) {
    if (block->type != type || block->dedicated) continue;
    largest = std::max(largest, block->size);
    if (const auto offset = take(*block, alignment, length)) return place(*block, *offset, length);
  }
  vk::DeviceSize size = std::clamp(2 * largest, preferred / kFirstBlockShare, preferred);
  while (size < length + alignment && size < preferred) size = std::min(2 * size, preferred);
  MemoryBlock* block = nullptr;
  try {
    block = &createBlock(type, size, false, nullptr);
  } catch (const vk::SystemError& e) {
    // No room for a whole block: the resource alone may still fit.
    if (!outOfMemory(e)) throw;
    return dedicated();
  }
  if (const auto offset = take(*block, alignment, length)) return place(*block, *offset, length);
  destroy(block);
  return dedicated();
}

MemoryBlock& MemoryPool::createBlock(uint32_t type, vk::DeviceSize size, bool dedicated, const Request* resource) {
  vk::MemoryAllocateInfo info(size, type);
  const vk::MemoryAllocateFlagsInfo addressInfo(vk::MemoryAllocateFlagBits::eDeviceAddress);
  vk::MemoryDedicatedAllocateInfo dedicatedInfo;
  const void* next = nullptr;
  if (deviceAddress_) next = &addressInfo;
  if (dedicated && resource) {
    dedicatedInfo = vk::MemoryDedicatedAllocateInfo(resource->image, resource->buffer);
    dedicatedInfo.pNext = next;
    next = &dedicatedInfo;
  }
  info.pNext = next;
  auto block = std::make_unique<MemoryBlock>();
  block->memory = vk::raii::DeviceMemory(device_, info);
  block->type = type;
  block->size = size;
  block->dedicated = dedicated;
  if (properties_.memoryTypes[type].propertyFlags & vk::MemoryPropertyFlagBits::eHostVisible)
    block->mapped = static_cast<std::byte*>(block->memory.mapMemory(0, VK_WHOLE_SIZE));
  if (!dedicated) block->free.emplace(0, size);
  blocks_.push_back(std::move(block));
  return *blocks_.back();
}

void MemoryPool::free(MemoryBlock* block, vk::DeviceSize offset, vk::DeviceSize length) {
  if (--block->allocations == 0) {
    destroy(block);
    return;
  }
  auto next = block->free.lower_bound(offset);
  if (next != block->free.end() && offset + length == next->first) {
    length += next->second;
    next = block->free.erase(next);
  }
  if (next != block->free.begin()) {
    const auto previous = std::prev(next);
    if (previous->first + previous->second == offset) {
      previous->second += length;
      return;
    }
  }
  block->free.emplace(offset, length);
}

void MemoryPool::destroy(MemoryBlock* block) {
  blocks_.erase(std::find_if(blocks_.begin(), blocks_.end(), [&](const auto& b) { return b.get() == block; }));
}

}  // namespace sombra::gpu
