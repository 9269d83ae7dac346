#include "sombra/gpu/device_request.hpp"

#include "device_features.hpp"

namespace sombra::gpu {

struct DeviceRequest::Chain {
  FeatureChain features;
};

DeviceRequest::DeviceRequest(VkPhysicalDevice physical, const std::vector<DeviceFeature>& leftOff)
    : chain_(std::make_unique<Chain>()) {
  requestFeatures(vk::PhysicalDevice(physical), leftOff, chain_->features, extensions_);
}

DeviceRequest::~DeviceRequest() = default;
DeviceRequest::DeviceRequest(DeviceRequest&&) noexcept = default;
DeviceRequest& DeviceRequest::operator=(DeviceRequest&&) noexcept = default;

const VkPhysicalDeviceFeatures2* DeviceRequest::features() const {
  return &static_cast<const VkPhysicalDeviceFeatures2&>(chain_->features.get<vk::PhysicalDeviceFeatures2>());
}

VkPhysicalDeviceFeatures& DeviceRequest::core() {
  return static_cast<VkPhysicalDeviceFeatures&>(chain_->features.get<vk::PhysicalDeviceFeatures2>().features);
}

VkPhysicalDeviceVulkan12Features& DeviceRequest::vulkan12() {
  return static_cast<VkPhysicalDeviceVulkan12Features&>(chain_->features.get<vk::PhysicalDeviceVulkan12Features>());
}

VkPhysicalDeviceVulkan13Features& DeviceRequest::vulkan13() {
  return static_cast<VkPhysicalDeviceVulkan13Features&>(chain_->features.get<vk::PhysicalDeviceVulkan13Features>());
}

std::vector<const char*> DeviceRequest::extensionNames() const {
  std::vector<const char*> names;
  for (const std::string& e : extensions_) names.push_back(e.c_str());
  return names;
}

}  // namespace sombra::gpu
