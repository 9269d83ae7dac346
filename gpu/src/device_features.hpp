#pragma once
// The one table of the optional device features (DeviceFeature): for each, its name, the
// extensions it needs and where a Vulkan feature chain or the subgroup properties say it is there.
// Detection (Context), the device sombra creates and the request a host follows (DeviceRequest)
// all read it, so a new feature is a new enumerator and its row.
#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include <vulkan/vulkan_raii.hpp>

#include "sombra/gpu/methods.hpp"

namespace sombra::gpu {

// The feature structures a device is queried for or created with.
using FeatureChain = vk::StructureChain<vk::PhysicalDeviceFeatures2, vk::PhysicalDeviceVulkan12Features,
                                        vk::PhysicalDeviceVulkan13Features,
                                        vk::PhysicalDeviceAccelerationStructureFeaturesKHR,
                                        vk::PhysicalDeviceRayQueryFeaturesKHR>;

struct DeviceFeatureRow {
  DeviceFeature feature;
  const char* name;  // featureName()
  // The device extensions it needs, all enabled with it (nullptr ends the list).
  std::array<const char*, 3> extensions;
  // Its flag in a feature chain, offered or enabled; nullptr where it is no feature bit.
  vk::Bool32* (*flag)(FeatureChain& chain);
  // The subgroup operations it needs in compute shaders; none where it is no subgroup operation.
  vk::SubgroupFeatureFlags subgroupOperations;
};

// Every row, in the order of the enum.
const std::array<DeviceFeatureRow, kDeviceFeatureCount>& deviceFeatureTable();

// Whether the device offers each feature but those in `leftOff`: its flag on in `chain` (what the
// device offers or was created with), its extensions among `extensions` and its subgroup
// operations in `subgroup`'s compute stage. Ray queries and acceleration structures count only
// together and with buffer device addresses (how sombra uses them).
std::array<bool, kDeviceFeatureCount> offeredFeatures(const FeatureChain& chain,
                                                      const std::vector<std::string>& extensions,
                                                      const vk::PhysicalDeviceSubgroupProperties& subgroup,
                                                      const std::vector<DeviceFeature>& leftOff);

// The features and extensions to create a device with on `physical`: Vulkan 1.3's dynamicRendering,
// synchronization2 and maintenance4, every DeviceFeature it offers but those in `leftOff`, and the
// features the mask and the counters' formats need (shaderStorageImageExtendedFormats,
// fragmentStoresAndAtomics) where offered. The acceleration-structure and ray-query structures are
// unlinked when neither is asked for.
void requestFeatures(vk::PhysicalDevice physical, const std::vector<DeviceFeature>& leftOff,
                     FeatureChain& chain, std::vector<std::string>& extensions);

// The features DeviceOptions::disabledFeatures names; throws InputError(input::kDisabledFeature, ...)
// naming an unknown one and the known ones.
std::vector<DeviceFeature> parseDisabledFeatures(const std::vector<std::string>& names);

}  // namespace sombra::gpu
