#pragma once
// What sombra asks of a Vulkan device that a host creates for it (ExternalDevice): the features
// and extensions to create the device with, chosen from what the physical device offers.
#include <memory>
#include <string>
#include <vector>

#include <vulkan/vulkan_core.h>

#include "sombra/gpu/methods.hpp"

namespace sombra::gpu {

class DeviceRequest {
 public:
  // Of what `physical` (a device of an instance from the system loader) offers: Vulkan 1.3's
  // dynamicRendering, synchronization2 and maintenance4; every DeviceFeature but those in
  // `leftOff`, with the extensions it needs (rayQuery and accelerationStructure only together and
  // with bufferDeviceAddress); shaderStorageImageExtendedFormats and fragmentStoresAndAtomics.
  // The same request sombra makes of the device it creates itself (DeviceOptions). Subgroup
  // operations are no device features but what the device does: leaving them off changes
  // nothing; ExternalDevice::disabledFeatures has sombra treat them as missing.
  explicit DeviceRequest(VkPhysicalDevice physical, const std::vector<DeviceFeature>& leftOff = {});
  ~DeviceRequest();
  DeviceRequest(DeviceRequest&&) noexcept;
  DeviceRequest& operator=(DeviceRequest&&) noexcept;

  // The chain to create the device with (VkDeviceCreateInfo::pNext) and to pass as
  // ExternalDevice::enabledFeatures: VkPhysicalDeviceFeatures2, then Vulkan 1.2's and 1.3's
  // features, then (with ray queries) those of acceleration structures and ray queries. Valid while
  // this request lives; a host turns on what it needs itself in core(), vulkan12() and vulkan13().
  const VkPhysicalDeviceFeatures2* features() const;
  VkPhysicalDeviceFeatures& core();
  VkPhysicalDeviceVulkan12Features& vulkan12();
  VkPhysicalDeviceVulkan13Features& vulkan13();
  // The device extensions to enable, also ExternalDevice::enabledExtensions.
  const std::vector<std::string>& extensions() const { return extensions_; }
  // extensions() as VkDeviceCreateInfo takes them (pointers into extensions()).
  std::vector<const char*> extensionNames() const;

 private:
  struct Chain;
  std::unique_ptr<Chain> chain_;
  std::vector<std::string> extensions_;
};

}  // namespace sombra::gpu
