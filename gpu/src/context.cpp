#include "context.hpp"

#include <algorithm>
#include <array>
#include <cstring>
#include <optional>
#include <stdexcept>

#include <fmt/format.h>

#include "sombra/gpu/input_names.hpp"
#include "sombra/util/error.hpp"

namespace sombra::gpu {
namespace {

constexpr const char* kValidationLayer = "VK_LAYER_KHRONOS_validation";
constexpr size_t kKeptMessages = 20;

// Higher is preferred: real GPUs before virtual ones before CPU implementations.
int typeRank(vk::PhysicalDeviceType type) {
  switch (type) {
    case vk::PhysicalDeviceType::eDiscreteGpu: return 3;
    case vk::PhysicalDeviceType::eIntegratedGpu: return 2;
    case vk::PhysicalDeviceType::eVirtualGpu: return 1;
    default: return 0;
  }
}

}  // namespace

VKAPI_ATTR VkBool32 VKAPI_CALL Context::countErrors(VkDebugUtilsMessageSeverityFlagBitsEXT severity,
                                                    VkDebugUtilsMessageTypeFlagsEXT,
                                                    const VkDebugUtilsMessengerCallbackDataEXT* data, void* user) {
  if (severity & VK_DEBUG_UTILS_MESSAGE_SEVERITY_ERROR_BIT_EXT) {
    auto* log = static_cast<ValidationLog*>(user);
    ++log->errors;
    if (log->messages.size() < kKeptMessages) log->messages.emplace_back(data->pMessage);
  }
  return VK_FALSE;
}

namespace {

// The caller's chain of enabled features, copied into a FeatureChain: structures it does not
// hold stay all false.
FeatureChain enabledFeatureChain(const VkPhysicalDeviceFeatures2* enabled) {
  FeatureChain chain;
  if (!enabled) return chain;
  chain.get<vk::PhysicalDeviceFeatures2>().features = vk::PhysicalDeviceFeatures(enabled->features);
  for (auto* next = static_cast<const VkBaseInStructure*>(enabled->pNext); next; next = next->pNext) {
    switch (next->sType) {
      case VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_VULKAN_1_2_FEATURES:
        chain.get<vk::PhysicalDeviceVulkan12Features>() =
            vk::PhysicalDeviceVulkan12Features(*reinterpret_cast<const VkPhysicalDeviceVulkan12Features*>(next));
        break;
      case VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_VULKAN_1_3_FEATURES:
        chain.get<vk::PhysicalDeviceVulkan13Features>() =
            vk::PhysicalDeviceVulkan13Features(*reinterpret_cast<const VkPhysicalDeviceVulkan13Features*>(next));
        break;
      case VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_ACCELERATION_STRUCTURE_FEATURES_KHR:
        chain.get<vk::PhysicalDeviceAccelerationStructureFeaturesKHR>() = vk::PhysicalDeviceAccelerationStructureFeaturesKHR(
            *reinterpret_cast<const VkPhysicalDeviceAccelerationStructureFeaturesKHR*>(next));
        break;
      case VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_RAY_QUERY_FEATURES_KHR:
        chain.get<vk::PhysicalDeviceRayQueryFeaturesKHR>() =
            vk::PhysicalDeviceRayQueryFeaturesKHR(*reinterpret_cast<const VkPhysicalDeviceRayQueryFeaturesKHR*>(next));
        break;
      default: break;
    }
  }
  // Copying the structures copied their pNext pointers too: relink them as this chain's.
  return FeatureChain(chain.get<vk::PhysicalDeviceFeatures2>().setPNext(nullptr),
                      chain.get<vk::PhysicalDeviceVulkan12Features>().setPNext(nullptr),
                      chain.get<vk::PhysicalDeviceVulkan13Features>().setPNext(nullptr),
                      chain.get<vk::PhysicalDeviceAccelerationStructureFeaturesKHR>().setPNext(nullptr),
                      chain.get<vk::PhysicalDeviceRayQueryFeaturesKHR>().setPNext(nullptr));
}

}  // namespace

Context::Context(const DeviceOptions& options) {
  const vk::ApplicationInfo app("sombra", 1, "sombra", 1, VK_API_VERSION_1_3);
  std::vector<const char*> layers, instanceExtensions;
  if (options.validation) {
    const auto available = context_.enumerateInstanceLayerProperties();
    const bool found = std::any_of(available.begin(), available.end(), [](const vk::LayerProperties& l) {
      return std::strcmp(l.layerName, kValidationLayer) == 0;
    });
    if (!found) throw std::runtime_error(fmt::format("validation requested but {} is not installed", kValidationLayer));
    layers.push_back(kValidationLayer);
    instanceExtensions.push_back(VK_EXT_DEBUG_UTILS_EXTENSION_NAME);
  }
  vk::InstanceCreateInfo instanceInfo({}, &app, layers, instanceExtensions);
  // Hazards between passes (a missing or too narrow barrier) are errors like any other.
  const std::array enables = {vk::ValidationFeatureEnableEXT::eSynchronizationValidation};
  const vk::ValidationFeaturesEXT validationFeatures(enables, {});
  if (options.validation) instanceInfo.pNext = &validationFeatures;
  instance_ = vk::raii::Instance(context_, instanceInfo);
  if (options.validation) {
    using Severity = vk::DebugUtilsMessageSeverityFlagBitsEXT;
    using Type = vk::DebugUtilsMessageTypeFlagBitsEXT;
    messenger_ = vk::raii::DebugUtilsMessengerEXT(
        instance_, vk::DebugUtilsMessengerCreateInfoEXT({}, Severity::eError | Severity::eWarning,
                                                        Type::eGeneral | Type::eValidation, &countErrors, log_.get()));
  }

  vk::raii::PhysicalDevices devices(instance_);
  std::string names;
  int bestRank = -1;
  for (auto& candidate : devices) {
    const auto properties = candidate.getProperties();
    const std::string name = properties.deviceName.data();
    names += (names.empty() ? "" : ", ") + name;
    if (properties.apiVersion < VK_API_VERSION_1_3) continue;
    const int rank = options.deviceName.empty() ? typeRank(properties.deviceType)
                                                : (name.find(options.deviceName) != std::string::npos ? 0 : -1);
    if (rank > bestRank) {
      bestRank = rank;
      physical_ = std::move(candidate);
      name_ = name;
    }
  }
  if (bestRank < 0) {
    if (!options.deviceName.empty())
      throw InputError(input::kDevice, fmt::format("no Vulkan 1.3 device matches '{}'; devices: {}",
                                                   options.deviceName, names.empty() ? "none" : names));
    throw std::runtime_error(fmt::format("no Vulkan 1.3 device found; devices: {}", names.empty() ? "none" : names));
  }

  const auto families = physical_.getQueueFamilyProperties();
  const auto wanted = vk::QueueFlagBits::eGraphics | vk::QueueFlagBits::eCompute;
  const auto family = std::find_if(families.begin(), families.end(), [&](const vk::QueueFamilyProperties& f) {
    return (f.queueFlags & wanted) == wanted && f.timestampValidBits > 0;
  });
  if (family == families.end())
    throw std::runtime_error(name_ + " has no graphics and compute queue with timestamps");
  queueFamily_ = uint32_t(family - families.begin());

  const auto offered = physical_.getFeatures2<vk::PhysicalDeviceFeatures2, vk::PhysicalDeviceVulkan13Features>();
  const auto& v13 = offered.get<vk::PhysicalDeviceVulkan13Features>();
  if (!v13.dynamicRendering || !v13.synchronization2)
    throw std::runtime_error(name_ + " lacks dynamicRendering or synchronization2");
  const std::vector<DeviceFeature> disabled = parseDisabledFeatures(options.disabledFeatures);
  FeatureChain enabled;
  std::vector<std::string> extensions;
  requestFeatures(*physical_, disabled, enabled, extensions);
  detectFeatures(enabled, extensions, disabled);
  std::vector<const char*> deviceExtensions;
  for (const std::string& e : extensions) deviceExtensions.push_back(e.c_str());
  const float priority = 1.0f;
  const vk::DeviceQueueCreateInfo queueInfo({}, queueFamily_, 1, &priority);
  vk::DeviceCreateInfo deviceInfo({}, queueInfo, {}, deviceExtensions);
  deviceInfo.pNext = &enabled.get<vk::PhysicalDeviceFeatures2>();
  device_ = vk::raii::Device(physical_, deviceInfo);
  finishSetup(0);
}

Context::Context(const ExternalDevice& external) : external_(true) {
  if (!external.instance || !external.physicalDevice || !external.device)
    throw std::invalid_argument("ExternalDevice: instance, physicalDevice and device must all be given");
  instance_ = vk::raii::Instance(context_, external.instance);
  physical_ = vk::raii::PhysicalDevice(instance_, external.physicalDevice);
  device_ = vk::raii::Device(physical_, external.device);
  // From here on the caller's handles are wrapped: a failure must let go of them, not destroy them.
  try {
    const auto properties = physical_.getProperties();
    name_ = properties.deviceName.data();
    if (properties.apiVersion < VK_API_VERSION_1_3)
      throw UnsupportedError(fmt::format("the caller's device {} is not a Vulkan 1.3 device", name_));
    const auto families = physical_.getQueueFamilyProperties();
    const auto wanted = vk::QueueFlagBits::eGraphics | vk::QueueFlagBits::eCompute;
    if (external.queueFamily >= families.size() || (families[external.queueFamily].queueFlags & wanted) != wanted ||
        families[external.queueFamily].timestampValidBits == 0 ||
        external.queueIndex >= families[external.queueFamily].queueCount)
      throw UnsupportedError(fmt::format("queue {} of family {} of {} is no graphics and compute queue with timestamps",
                                         external.queueIndex, external.queueFamily, name_));
    queueFamily_ = external.queueFamily;

    const FeatureChain enabled = enabledFeatureChain(external.enabledFeatures);
    const auto& v13 = enabled.get<vk::PhysicalDeviceVulkan13Features>();
    for (const auto& [on, feature] : {std::pair{bool(v13.dynamicRendering), "dynamicRendering"},
                                      std::pair{bool(v13.synchronization2), "synchronization2"},
                                      std::pair{bool(v13.maintenance4), "maintenance4"}})
      if (!on) throw UnsupportedError(fmt::format("sombra needs the caller's device to enable Vulkan 1.3 {}", feature));
    detectFeatures(enabled, external.enabledExtensions, parseDisabledFeatures(external.disabledFeatures));
    finishSetup(external.queueIndex);
  } catch (...) {
    releaseExternal();
    throw;
  }
}

Context::~Context() {
  if (pipelineCache_) pipelineCache_->save();
  if (external_) releaseExternal();
}

void Context::releaseExternal() {
  // The caller's instance and device stay: destroy what sombra made on them, then let go.
  sharedPipelines_.clear();
  pipelineCache_.reset();
  memory_.reset();
  pool_.clear();
  device_.release();
  physical_.release();
  instance_.release();
}

void Context::detectFeatures(const FeatureChain& enabled, const std::vector<std::string>& extensions,
                             const std::vector<DeviceFeature>& disabled) {
  const auto& core = enabled.get<vk::PhysicalDeviceFeatures2>().features;
  const auto subgroup = physical_.getProperties2<vk::PhysicalDeviceProperties2, vk::PhysicalDeviceSubgroupProperties>()
                            .get<vk::PhysicalDeviceSubgroupProperties>();
  features_.offered = offeredFeatures(enabled, extensions, subgroup, disabled);
  features_.subgroupSize = subgroup.subgroupSize;
  const auto r8 = physical_.getFormatProperties(vk::Format::eR8Unorm).optimalTilingFeatures;
  // The r8 image format in shaders is an extended storage format.
  features_.r8StorageImage = bool(r8 & vk::FormatFeatureFlagBits::eStorageImage) && core.shaderStorageImageExtendedFormats;
  const auto r32f = physical_.getFormatProperties(vk::Format::eR32Sfloat).optimalTilingFeatures;
  features_.floatCounter = bool(r32f & vk::FormatFeatureFlagBits::eColorAttachmentBlend) &&
                           bool(r32f & vk::FormatFeatureFlagBits::eStorageImage);
  for (const vk::Format format : {vk::Format::eD32SfloatS8Uint, vk::Format::eD24UnormS8Uint}) {
    const auto f = physical_.getFormatProperties(format).optimalTilingFeatures;
    if (f & vk::FormatFeatureFlagBits::eDepthStencilAttachment) {
      features_.depthStencilFormat = format;
      break;
    }
  }
  features_.fragmentStoresAndAtomics = core.fragmentStoresAndAtomics;
  if (features_.has(DeviceFeature::ConservativeRasterization)) {
    const auto properties =
        physical_.getProperties2<vk::PhysicalDeviceProperties2, vk::PhysicalDeviceConservativeRasterizationPropertiesEXT>();
    features_.maxExtraOverestimation =
        properties.get<vk::PhysicalDeviceConservativeRasterizationPropertiesEXT>().maxExtraPrimitiveOverestimationSize;
  }
  features_.subPixelPrecisionBits = physical_.getProperties().limits.subPixelPrecisionBits;
}

void Context::finishSetup(uint32_t queueIndex) {
  timestampPeriod_ = physical_.getProperties().limits.timestampPeriod;
  queue_ = *device_.getQueue(queueFamily_, queueIndex);
  pool_ = vk::raii::CommandPool(
      device_, vk::CommandPoolCreateInfo(vk::CommandPoolCreateFlagBits::eResetCommandBuffer, queueFamily_));
  memory_ = std::make_unique<MemoryPool>(device_, physical_, features_.has(DeviceFeature::BufferDeviceAddress), name_);
  pipelineCache_ = std::make_unique<PipelineCache>(device_, physical_.getProperties());
}

void Context::require(bool supported, const std::string& who, const std::string& feature) {
  if (!supported) throw UnsupportedError(fmt::format("{} needs {}", who, feature));
}

namespace {

vk::MemoryPropertyFlags memoryProperties(Memory memory) {
  using Flag = vk::MemoryPropertyFlagBits;
  return memory == Memory::HostVisible ? Flag::eHostVisible | Flag::eHostCoherent : vk::MemoryPropertyFlags(Flag::eDeviceLocal);
}

}  // namespace

Buffer Context::createBuffer(vk::DeviceSize size, vk::BufferUsageFlags usage, Memory memory, const char* what) const {
  const vk::DeviceSize range = physical_.getProperties().limits.maxStorageBufferRange;
  if ((usage & vk::BufferUsageFlagBits::eStorageBuffer) && size > range) {
    constexpr double kMB = 1024.0 * 1024.0;
    throw std::runtime_error(fmt::format("{}: {:.0f} MB exceed maxStorageBufferRange ({:.0f} MB) of {}", what,
                                         double(size) / kMB, double(range) / kMB, name_));
  }
  Buffer b;
  b.size = size;
  b.buffer = vk::raii::Buffer(device_, vk::BufferCreateInfo({}, size, usage));
  b.memory = memory_->bind(b.buffer, memoryProperties(memory));
  if (memory == Memory::HostVisible) b.mapped = b.memory.mapped();
  if (usage & vk::BufferUsageFlagBits::eShaderDeviceAddress)
    b.address = device_.getBufferAddress(vk::BufferDeviceAddressInfo(*b.buffer));
  return b;
}

Buffer Context::uploadBuffer(const void* bytes, vk::DeviceSize size, vk::BufferUsageFlags usage,
                             const char* what) const {
  Buffer b = createBuffer(size, usage | vk::BufferUsageFlagBits::eTransferDst, Memory::DeviceLocal, what);
  const Buffer staging = createBuffer(size, vk::BufferUsageFlagBits::eTransferSrc, Memory::HostVisible);
  std::memcpy(staging.mapped, bytes, size);
  submitAndWait([&](vk::CommandBuffer cmd) { cmd.copyBuffer(*staging.buffer, *b.buffer, vk::BufferCopy(0, 0, size)); });
  return b;
}

void Context::writeBuffer(const Buffer& buffer, const void* bytes, vk::DeviceSize size) const {
  if (size == 0) return;
  const Buffer staging = createBuffer(size, vk::BufferUsageFlagBits::eTransferSrc, Memory::HostVisible);
  std::memcpy(staging.mapped, bytes, size);
  submitAndWait([&](vk::CommandBuffer cmd) {
    memoryBarrier(cmd, vk::PipelineStageFlagBits2::eAllCommands, vk::AccessFlagBits2::eMemoryRead,
                  vk::PipelineStageFlagBits2::eCopy, vk::AccessFlagBits2::eTransferWrite);
    cmd.copyBuffer(*staging.buffer, *buffer.buffer, vk::BufferCopy(0, 0, size));
    memoryBarrier(cmd, vk::PipelineStageFlagBits2::eCopy, vk::AccessFlagBits2::eTransferWrite,
                  vk::PipelineStageFlagBits2::eAllCommands, vk::AccessFlagBits2::eMemoryRead);
  });
}

Image Context::createImage(uint32_t width, uint32_t height, vk::Format format, vk::ImageUsageFlags usage,
                           vk::ImageAspectFlags viewAspect, uint32_t layers, bool arrayView) const {
  const uint32_t side = physical_.getProperties().limits.maxImageDimension2D;
  if (width > side || height > side)
    throw std::runtime_error(
        fmt::format("a {}x{} image exceeds maxImageDimension2D ({}) of {}", width, height, side, name_));
  Image image;
  image.format = format;
  image.layers = layers;
  image.image = vk::raii::Image(device_, vk::ImageCreateInfo({}, vk::ImageType::e2D, format, vk::Extent3D(width, height, 1),
                                                             1, layers, vk::SampleCountFlagBits::e1,
                                                             vk::ImageTiling::eOptimal, usage));
  image.memory = memory_->bind(image.image, memoryProperties(Memory::DeviceLocal));
  image.bytes = image.memory.size();
  image.view = vk::raii::ImageView(
      device_, vk::ImageViewCreateInfo({}, *image.image, layers > 1 || arrayView ? vk::ImageViewType::e2DArray : vk::ImageViewType::e2D,
                                       format, {}, vk::ImageSubresourceRange(viewAspect, 0, 1, 0, layers)));
  return image;
}

vk::raii::ShaderModule Context::shaderModule(const std::vector<uint32_t>& spirv) const {
  return vk::raii::ShaderModule(device_, vk::ShaderModuleCreateInfo({}, spirv));
}

template <typename Info>
vk::raii::Pipeline Context::createPipelineWithFeedback(Info info) const {
  vk::PipelineCreationFeedback feedback;
  vk::PipelineCreationFeedbackCreateInfo feedbackInfo(&feedback, 0, nullptr, info.pNext);
  info.pNext = &feedbackInfo;
  vk::raii::Pipeline pipeline(device_, pipelineCache_->cache(), info);
  ++pipelinesCreated_;
  using Flag = vk::PipelineCreationFeedbackFlagBits;
  if ((feedback.flags & Flag::eValid) && (feedback.flags & Flag::eApplicationPipelineCacheHit)) ++pipelineCacheHits_;
  return pipeline;
}

SharedPipeline Context::sharedComputePipeline(const std::vector<uint32_t>& spirv,
                                             const vk::SpecializationInfo* specialization, vk::PipelineLayout layout,
                                             const std::string& layoutKey) const {
  std::string key = layoutKey;
  const auto append = [&key](const void* bytes, size_t size) { key.append(static_cast<const char*>(bytes), size); };
  const uint64_t entries = specialization ? specialization->mapEntryCount : 0;
  const uint64_t dataBytes = specialization ? specialization->dataSize : 0;
  append(&entries, sizeof entries);
  append(&dataBytes, sizeof dataBytes);
  if (specialization) {
    append(specialization->pMapEntries, entries * sizeof(VkSpecializationMapEntry));
    append(specialization->pData, dataBytes);
  }
  append(spirv.data(), spirv.size() * sizeof(uint32_t));
  if (const auto made = sharedPipelines_.find(key); made != sharedPipelines_.end()) {
    ++pipelinesShared_;
    return SharedPipeline(made->second);
  }
  const vk::raii::ShaderModule shader = shaderModule(spirv);
  auto pipeline = std::make_shared<const vk::raii::Pipeline>(createPipeline(vk::ComputePipelineCreateInfo(
      {}, vk::PipelineShaderStageCreateInfo({}, vk::ShaderStageFlagBits::eCompute, *shader, "main", specialization),
      layout)));
  sharedPipelines_.emplace(std::move(key), pipeline);
  return SharedPipeline(std::move(pipeline));
}

vk::raii::Pipeline Context::createPipeline(const vk::ComputePipelineCreateInfo& info) const {
  return createPipelineWithFeedback(info);
}

vk::raii::Pipeline Context::createPipeline(const vk::GraphicsPipelineCreateInfo& info) const {
  return createPipelineWithFeedback(info);
}

vk::raii::CommandBuffer Context::beginOneTime() const {
  vk::raii::CommandBuffers buffers(device_, vk::CommandBufferAllocateInfo(*pool_, vk::CommandBufferLevel::ePrimary, 1));
  vk::raii::CommandBuffer cmd = std::move(buffers.front());
  cmd.begin(vk::CommandBufferBeginInfo(vk::CommandBufferUsageFlagBits::eOneTimeSubmit));
  return cmd;
}

void Context::endOneTime(vk::raii::CommandBuffer& cmd) const {
  cmd.end();
  const vk::raii::Fence fence(device_, vk::FenceCreateInfo());
  const vk::CommandBuffer handle = *cmd;
  queue_.submit(vk::SubmitInfo({}, {}, handle), *fence);
  if (device_.waitForFences(*fence, true, UINT64_MAX) != vk::Result::eSuccess)
    throw std::runtime_error("waiting for a one-time command failed");
}

void imageBarrier(vk::CommandBuffer cmd, vk::Image image, vk::ImageAspectFlags aspect, vk::ImageLayout from,
                  vk::ImageLayout to, vk::PipelineStageFlags2 srcStage, vk::AccessFlags2 srcAccess,
                  vk::PipelineStageFlags2 dstStage, vk::AccessFlags2 dstAccess) {
  const vk::ImageMemoryBarrier2 barrier(srcStage, srcAccess, dstStage, dstAccess, from, to, VK_QUEUE_FAMILY_IGNORED,
                                        VK_QUEUE_FAMILY_IGNORED, image,
                                        vk::ImageSubresourceRange(aspect, 0, 1, 0, VK_REMAINING_ARRAY_LAYERS));
  cmd.pipelineBarrier2(vk::DependencyInfo({}, {}, {}, barrier));
}

void memoryBarrier(vk::CommandBuffer cmd, vk::PipelineStageFlags2 srcStage, vk::AccessFlags2 srcAccess,
                   vk::PipelineStageFlags2 dstStage, vk::AccessFlags2 dstAccess) {
  const vk::MemoryBarrier2 barrier(srcStage, srcAccess, dstStage, dstAccess);
  cmd.pipelineBarrier2(vk::DependencyInfo({}, barrier));
}

}  // namespace sombra::gpu
