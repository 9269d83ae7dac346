#pragma once
// Device memory for the context's buffers and images: a few large blocks per memory type, each
// sub-allocated first-fit from a free list, instead of one vkAllocateMemory per resource (drivers
// cap their number, maxMemoryAllocationCount, and each one is slow).
//
// Placement: a range starts at a multiple of its resource's alignment (VkMemoryRequirements). An
// optimal-tiling image takes whole pages of bufferImageGranularity (its start aligned to a page,
// its length rounded up to pages), so no page ever holds both an image and a linear buffer, which
// the granularity forbids; buffers pack among themselves with their own alignment only.
// A resource larger than half a block, or one the driver prefers or requires in memory of its own
// (VkMemoryDedicatedRequirements), gets a dedicated allocation, as does a resource whose new block
// the device could not allocate. A memory type's blocks start at an eighth of the preferred size
// and double with each new block up to it (256 MiB; an eighth of a heap of 1 GiB or less). A block
// is freed as soon as its last range returns.
//
// Blocks of host-visible memory types stay mapped while they live: an allocation's mapped() points
// at its range.
//
// Threading: not synchronized. The pool is used as the context is, from one thread at a time
// (ExternalDevice's contract: the thread calling Renderer and Session functions); allocating or
// freeing from several threads at once needs a lock around every call, destruction of the
// Buffer or Image that holds an allocation included.
#include <cstdint>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include <vulkan/vulkan_raii.hpp>

namespace sombra::gpu {

class MemoryPool;
struct MemoryBlock;

// A range of one block, bound to one buffer or image; returns the range to its pool when destroyed
// (or assigned over). Move-only; the pool must outlive it.
class MemoryAllocation {
 public:
  MemoryAllocation() = default;
  MemoryAllocation(MemoryAllocation&& other) noexcept;
  MemoryAllocation& operator=(MemoryAllocation&& other) noexcept;
  ~MemoryAllocation();
  MemoryAllocation(const MemoryAllocation&) = delete;
  MemoryAllocation& operator=(const MemoryAllocation&) = delete;

  explicit operator bool() const { return block_ != nullptr; }
  vk::DeviceMemory memory() const;
  vk::DeviceSize offset() const { return offset_; }
  // What the resource needs (VkMemoryRequirements::size); its range may be longer.
  vk::DeviceSize size() const { return size_; }
  uint32_t memoryType() const;
  bool dedicated() const;
  // Into the block's persistent mapping at offset(); null unless the memory type is host visible.
  void* mapped() const;

 private:
  friend class MemoryPool;
  void release();

  MemoryPool* pool_ = nullptr;
  MemoryBlock* block_ = nullptr;
  vk::DeviceSize offset_ = 0;
  vk::DeviceSize size_ = 0;
  vk::DeviceSize reserved_ = 0;  // the range's length: size_ rounded up to granularity pages for images
};

class MemoryPool {
 public:
  // `deviceAddress`: every block may hold buffers read by device address (VkMemoryAllocateFlagsInfo;
  // only with the device's bufferDeviceAddress feature on). `deviceName` names the device in errors.
  // Images take pages of the least common multiple of bufferImageGranularity and `imagePage`
  // (coarser pages are always valid, only wider apart: tests see the placement on devices whose
  // granularity is 1). The device must outlive the pool.
  MemoryPool(const vk::raii::Device& device, const vk::raii::PhysicalDevice& physical, bool deviceAddress,
             std::string deviceName, vk::DeviceSize imagePage = 1);
  // Frees every block; every allocation must be gone by then.
  ~MemoryPool();
  MemoryPool(const MemoryPool&) = delete;
  MemoryPool& operator=(const MemoryPool&) = delete;

  // Memory of the first type of the resource's memoryTypeBits with all of `properties`, bound to
  // the resource. Throws std::runtime_error naming the device when no type has them, and
  // vk::OutOfDeviceMemoryError (or the host one) when even a dedicated allocation fails.
  MemoryAllocation bind(const vk::raii::Buffer& buffer, vk::MemoryPropertyFlags properties);
  MemoryAllocation bind(const vk::raii::Image& image, vk::MemoryPropertyFlags properties);

  // Device-memory objects the pool holds (blocks and dedicated allocations), and their bytes.
  size_t blockCount() const { return blocks_.size(); }
  uint64_t blockBytes() const;
  // The size a memory type's blocks grow to; a resource above half of it is allocated on its own.
  vk::DeviceSize preferredBlockSize(uint32_t memoryType) const;
  // The page images take (see the constructor).
  vk::DeviceSize imagePage() const { return granularity_; }

 private:
  friend class MemoryAllocation;

  struct Request {
    vk::MemoryRequirements requirements;
    bool dedicated = false;  // the driver prefers or requires it
    bool optimalTiling = false;
    vk::Buffer buffer;  // the resource, named in a dedicated allocation
    vk::Image image;
  };

  MemoryAllocation allocate(const Request& request, vk::MemoryPropertyFlags properties);
  uint32_t memoryType(uint32_t typeBits, vk::MemoryPropertyFlags properties) const;
  // A new block of `size` bytes of `type`; throws as vkAllocateMemory.
  MemoryBlock& createBlock(uint32_t type, vk::DeviceSize size, bool dedicated, const Request* resource);
  // Returns a range; the block goes when it was the last.
  void free(MemoryBlock* block, vk::DeviceSize offset, vk::DeviceSize length);
  void destroy(MemoryBlock* block);

  const vk::raii::Device& device_;
  vk::PhysicalDeviceMemoryProperties properties_;
  vk::DeviceSize granularity_ = 1;
  bool deviceAddress_ = false;
  std::string deviceName_;
  std::vector<std::unique_ptr<MemoryBlock>> blocks_;
};

}  // namespace sombra::gpu
