#pragma once
// Instance, device, queue and the helpers every pass shares: memory (a pool of blocks), buffers,
// images, pipelines (through the pipeline cache), one-time command submission and the features the
// device offers.
#include <array>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <string>
#include <unordered_map>
#include <vector>

#include <vulkan/vulkan_raii.hpp>

#include "device_features.hpp"
#include "memory_pool.hpp"
#include "pipeline_cache.hpp"
#include "sombra/gpu/renderer.hpp"

namespace sombra::gpu {

// What the device supports among the features some method needs; all supported ones are enabled.
struct DeviceFeatures {
  // Each DeviceFeature the device offers (or the caller enabled), less those disabled
  // (DeviceOptions::disabledFeatures); shaderClipDistance clips the stencil methods' sides to the
  // scene, geometryShader is also what gl_PrimitiveID in fragment shaders needs.
  std::array<bool, kDeviceFeatureCount> offered{};
  uint32_t subgroupSize = 1;  // the device's (never assume 32 or 64)
  bool r8StorageImage = false;  // R8_UNORM as storage image (the mask)
  bool fragmentStoresAndAtomics = false;
  // With VK_EXT_conservative_rasterization: overestimation's largest extra size in pixels; and the
  // rasterizer's sub-pixel precision (subPixelPrecisionBits).
  float maxExtraOverestimation = 0.0f;
  uint32_t subPixelPrecisionBits = 0;
  // R32_SFLOAT as blendable colour attachment and storage image: the stencil methods' counter of
  // more than 255 overlapping volumes.
  bool floatCounter = false;
  vk::Format depthStencilFormat = vk::Format::eUndefined;

  bool has(DeviceFeature feature) const { return offered[uint32_t(feature)]; }
};

// Buffers and images hold their memory as a range of the context's pool (declared first, so it
// returns after the resource is gone) and must not outlive the context.
struct Buffer {
  MemoryAllocation memory;
  vk::raii::Buffer buffer{nullptr};
  vk::DeviceSize size = 0;
  void* mapped = nullptr;         // host-visible buffers stay mapped (into their pool block)
  vk::DeviceAddress address = 0;  // with eShaderDeviceAddress usage
};

struct Image {
  MemoryAllocation memory;
  vk::raii::Image image{nullptr};
  vk::raii::ImageView view{nullptr};
  vk::Format format = vk::Format::eUndefined;
  vk::DeviceSize bytes = 0;
  uint32_t layers = 1;
};

enum class Memory { DeviceLocal, HostVisible };

// A pipeline that several owners may hold (Context::sharedComputePipeline()); like the context's
// other objects it must not outlive the context. `*p` is the handle (null when empty).
class SharedPipeline {
 public:
  SharedPipeline(std::nullptr_t = nullptr) {}
  explicit SharedPipeline(std::shared_ptr<const vk::raii::Pipeline> pipeline) : pipeline_(std::move(pipeline)) {}
  vk::Pipeline operator*() const { return pipeline_ ? vk::Pipeline(**pipeline_) : vk::Pipeline(); }

 private:
  std::shared_ptr<const vk::raii::Pipeline> pipeline_;
};

// Threading: one thread at a time (ExternalDevice's contract); the memory pool, the pipeline cache
// and the counters are not synchronized.
class Context {
 public:
  // Creates its own instance and device.
  explicit Context(const DeviceOptions& options);
  // Works on the caller's device (ExternalDevice's contract): the features are those the caller
  // enabled, and the instance and device outlive the context, which destroys neither.
  explicit Context(const ExternalDevice& external);
  // Writes the pipeline cache back (PipelineCache::save) before the device goes.
  ~Context();
  Context(const Context&) = delete;
  Context& operator=(const Context&) = delete;

  // Throws UnsupportedError("<who> needs <feature>") unless `supported`.
  static void require(bool supported, const std::string& who, const std::string& feature);

  // Throws std::runtime_error naming `what` and the limit when a storage buffer is larger than
  // maxStorageBufferRange (shaders bind buffers whole), e.g. "silhouette copies: 312 MB exceed
  // maxStorageBufferRange (128 MB) of <device>".
  Buffer createBuffer(vk::DeviceSize size, vk::BufferUsageFlags usage, Memory memory,
                      const char* what = "storage buffer") const;
  // A device-local buffer holding `bytes`, filled through a staging buffer (waits for the copy);
  // limits as createBuffer().
  Buffer uploadBuffer(const void* bytes, vk::DeviceSize size, vk::BufferUsageFlags usage,
                      const char* what = "storage buffer") const;
  // Overwrites the first `size` bytes of `buffer` (made with eTransferDst, as uploadBuffer's are)
  // with `bytes` through a staging buffer, and makes them visible to every later command; waits.
  void writeBuffer(const Buffer& buffer, const void* bytes, vk::DeviceSize size) const;
  // Throws std::runtime_error naming the limit when a side exceeds maxImageDimension2D.
  // An image of `layers` layers whose view covers them all: a 2D array view when `layers` > 1 or
  // `arrayView`, else a 2D view.
  Image createImage(uint32_t width, uint32_t height, vk::Format format, vk::ImageUsageFlags usage,
                    vk::ImageAspectFlags viewAspect, uint32_t layers = 1, bool arrayView = false) const;
  vk::raii::ShaderModule shaderModule(const std::vector<uint32_t>& spirv) const;
  // Every pipeline is made here, through the pipeline cache, and counted: frames record with
  // pipelines made while their method was set up, never with one made while recording.
  vk::raii::Pipeline createPipeline(const vk::ComputePipelineCreateInfo& info) const;
  vk::raii::Pipeline createPipeline(const vk::GraphicsPipelineCreateInfo& info) const;
  // The compute pipeline of `spirv` (entry point "main") with `specialization` (may be null) over
  // `layout`, which `layoutKey` describes: the same key for every identically defined layout, a
  // different one for any other. Made once per context and handed out again for the same shader,
  // constants and key, and kept until the context goes: lavapipe spends seconds on a large shader
  // each time it is made (its VkPipelineCache keeps nothing), and methods make the same
  // pipelines scene after scene. Vulkan binds a pipeline with any layout identically defined to
  // the one it was made with (compatible for every set and the push constants), and maintenance4
  // lets that one be destroyed first.
  SharedPipeline sharedComputePipeline(const std::vector<uint32_t>& spirv, const vk::SpecializationInfo* specialization,
                                       vk::PipelineLayout layout, const std::string& layoutKey) const;
  // Pipelines made so far, how many of them the driver found in the pipeline cache
  // (VkPipelineCreationFeedback; 0 where the driver does not say), and how many times
  // sharedComputePipeline() handed out one made before instead.
  uint64_t pipelinesCreated() const { return pipelinesCreated_; }
  uint64_t pipelineCacheHits() const { return pipelineCacheHits_; }
  uint64_t pipelinesShared() const { return pipelinesShared_; }
  const PipelineCache& pipelineCache() const { return *pipelineCache_; }
  const MemoryPool& memoryPool() const { return *memory_; }
  // Records with `record` into a fresh command buffer, submits it and waits for it.
  template <typename Record>
  void submitAndWait(Record&& record) const {
    vk::raii::CommandBuffer cmd = beginOneTime();
    record(*cmd);
    endOneTime(cmd);
  }

  const vk::raii::Device& device() const { return device_; }
  const vk::raii::PhysicalDevice& physicalDevice() const { return physical_; }
  vk::Queue queue() const { return queue_; }
  const vk::raii::CommandPool& commandPool() const { return pool_; }
  const DeviceFeatures& features() const { return features_; }
  const std::string& name() const { return name_; }
  float timestampPeriodNs() const { return timestampPeriod_; }
  uint64_t validationErrors() const { return log_->errors; }
  const std::vector<std::string>& validationMessages() const { return log_->messages; }

 private:
  static VKAPI_ATTR VkBool32 VKAPI_CALL countErrors(VkDebugUtilsMessageSeverityFlagBitsEXT severity,
                                                    VkDebugUtilsMessageTypeFlagsEXT type,
                                                    const VkDebugUtilsMessengerCallbackDataEXT* data, void* user);
  // features_ from what the device was created with, less `disabled`.
  void detectFeatures(const FeatureChain& enabled, const std::vector<std::string>& extensions,
                      const std::vector<DeviceFeature>& disabled);
  // Queue, command pool and timestamp period, once device_ exists.
  void finishSetup(uint32_t queueIndex);
  // Destroys what the context made on the caller's device and lets go of its handles.
  void releaseExternal();
  vk::raii::CommandBuffer beginOneTime() const;
  void endOneTime(vk::raii::CommandBuffer& cmd) const;
  template <typename Info>
  vk::raii::Pipeline createPipelineWithFeedback(Info info) const;

  struct ValidationLog {
    uint64_t errors = 0;
    std::vector<std::string> messages;  // the first few
  };
  // On the heap: the messenger keeps a pointer to it.
  std::unique_ptr<ValidationLog> log_ = std::make_unique<ValidationLog>();
  bool external_ = false;  // instance_ and device_ are the caller's
  vk::raii::Context context_;
  vk::raii::Instance instance_{nullptr};
  vk::raii::DebugUtilsMessengerEXT messenger_{nullptr};
  vk::raii::PhysicalDevice physical_{nullptr};
  vk::raii::Device device_{nullptr};
  vk::Queue queue_;
  uint32_t queueFamily_ = 0;
  vk::raii::CommandPool pool_{nullptr};
  // Made once the device is (finishSetup), gone before it; pointers, as const functions allocate.
  std::unique_ptr<MemoryPool> memory_;
  std::unique_ptr<PipelineCache> pipelineCache_;
  // sharedComputePipeline()'s, by the bytes of the layout key, the constants and the shader; gone
  // before the device.
  mutable std::unordered_map<std::string, std::shared_ptr<const vk::raii::Pipeline>> sharedPipelines_;
  mutable uint64_t pipelinesCreated_ = 0;
  mutable uint64_t pipelineCacheHits_ = 0;
  mutable uint64_t pipelinesShared_ = 0;
  DeviceFeatures features_;
  std::string name_;
  float timestampPeriod_ = 1.0f;
};

// Layout transition of all of `image` (every layer) with a synchronization2 barrier.
void imageBarrier(vk::CommandBuffer cmd, vk::Image image, vk::ImageAspectFlags aspect, vk::ImageLayout from,
                  vk::ImageLayout to, vk::PipelineStageFlags2 srcStage, vk::AccessFlags2 srcAccess,
                  vk::PipelineStageFlags2 dstStage, vk::AccessFlags2 dstAccess);
// Global memory dependency between two stages.
void memoryBarrier(vk::CommandBuffer cmd, vk::PipelineStageFlags2 srcStage, vk::AccessFlags2 srcAccess,
                   vk::PipelineStageFlags2 dstStage, vk::AccessFlags2 dstAccess);

}  // namespace sombra::gpu
