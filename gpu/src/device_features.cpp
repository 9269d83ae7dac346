#include "device_features.hpp"

#include <algorithm>
#include <stdexcept>

#include <fmt/format.h>

#include "sombra/gpu/input_names.hpp"
#include "sombra/util/error.hpp"

namespace sombra::gpu {
namespace {

using F = DeviceFeature;
using Op = vk::SubgroupFeatureFlagBits;

vk::Bool32* coreFlag(FeatureChain& c, vk::Bool32 vk::PhysicalDeviceFeatures::*member) {
  return &(c.get<vk::PhysicalDeviceFeatures2>().features.*member);
}

bool hasName(const std::vector<std::string>& names, const char* name) {
  return std::find(names.begin(), names.end(), name) != names.end();
}

constexpr std::array<DeviceFeatureRow, kDeviceFeatureCount> kTable = {{
      {F::RayQuery, "rayQuery", {VK_KHR_RAY_QUERY_EXTENSION_NAME},
       [](FeatureChain& c) { return &c.get<vk::PhysicalDeviceRayQueryFeaturesKHR>().rayQuery; }, {}},
      {F::AccelerationStructure, "accelerationStructure",
       {VK_KHR_ACCELERATION_STRUCTURE_EXTENSION_NAME, VK_KHR_DEFERRED_HOST_OPERATIONS_EXTENSION_NAME},
       [](FeatureChain& c) {
         return &c.get<vk::PhysicalDeviceAccelerationStructureFeaturesKHR>().accelerationStructure;
       },
       {}},
      {F::BufferDeviceAddress, "bufferDeviceAddress", {},
       [](FeatureChain& c) { return &c.get<vk::PhysicalDeviceVulkan12Features>().bufferDeviceAddress; }, {}},
      {F::DepthClamp, "depthClamp", {},
       [](FeatureChain& c) { return coreFlag(c, &vk::PhysicalDeviceFeatures::depthClamp); }, {}},
      {F::ShaderClipDistance, "shaderClipDistance", {},
       [](FeatureChain& c) { return coreFlag(c, &vk::PhysicalDeviceFeatures::shaderClipDistance); }, {}},
      {F::GeometryShader, "geometryShader", {},
       [](FeatureChain& c) { return coreFlag(c, &vk::PhysicalDeviceFeatures::geometryShader); }, {}},
      {F::TessellationShader, "tessellationShader", {},
       [](FeatureChain& c) { return coreFlag(c, &vk::PhysicalDeviceFeatures::tessellationShader); }, {}},
      {F::SubgroupBallot, "subgroupBallot", {}, nullptr, Op::eBallot},
      {F::SubgroupArithmetic, "subgroupArithmetic", {}, nullptr, Op::eArithmetic},
      {F::ConservativeRasterization, "conservativeRasterization", {VK_EXT_CONSERVATIVE_RASTERIZATION_EXTENSION_NAME},
       nullptr, {}},
}};

constexpr bool rowsInEnumOrder() {
  for (uint32_t i = 0; i < kTable.size(); ++i)
    if (uint32_t(kTable[i].feature) != i || !kTable[i].name) return false;
  return true;
}
static_assert(rowsInEnumOrder(), "one row per DeviceFeature, in the order of the enum");

// Ray queries are used with acceleration structures reached by device address, or not at all.
void pairRayTracing(std::array<bool, kDeviceFeatureCount>& features) {
  bool& rayQuery = features[uint32_t(F::RayQuery)];
  bool& accelerationStructure = features[uint32_t(F::AccelerationStructure)];
  if (!(rayQuery && accelerationStructure && features[uint32_t(F::BufferDeviceAddress)]))
    rayQuery = accelerationStructure = false;
}

}  // namespace

const std::array<DeviceFeatureRow, kDeviceFeatureCount>& deviceFeatureTable() { return kTable; }

const std::vector<DeviceFeature>& deviceFeatures() {
  static const std::vector<DeviceFeature> features = [] {
    std::vector<DeviceFeature> f;
    for (const DeviceFeatureRow& row : deviceFeatureTable()) f.push_back(row.feature);
    return f;
  }();
  return features;
}

const char* featureName(DeviceFeature feature) {
  if (uint32_t(feature) >= kTable.size()) throw std::logic_error("unknown device feature");
  return kTable[uint32_t(feature)].name;
}

const std::vector<std::string>& deviceFeatureNames() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> n;
    for (const DeviceFeatureRow& row : deviceFeatureTable()) n.emplace_back(row.name);
    return n;
  }();
  return names;
}

std::optional<DeviceFeature> parseDeviceFeature(const std::string& name) {
  for (const DeviceFeatureRow& row : deviceFeatureTable())
    if (name == row.name) return row.feature;
  return std::nullopt;
}

std::array<bool, kDeviceFeatureCount> offeredFeatures(const FeatureChain& chain,
                                                      const std::vector<std::string>& extensions,
                                                      const vk::PhysicalDeviceSubgroupProperties& subgroup,
                                                      const std::vector<DeviceFeature>& leftOff) {
  FeatureChain copy = chain;
  const bool computeSubgroups = bool(subgroup.supportedStages & vk::ShaderStageFlagBits::eCompute);
  std::array<bool, kDeviceFeatureCount> offered{};
  for (const DeviceFeatureRow& row : deviceFeatureTable()) {
    bool on = !row.flag || *row.flag(copy);
    for (const char* extension : row.extensions)
      if (extension) on = on && hasName(extensions, extension);
    if (row.subgroupOperations)
      on = on && computeSubgroups && (subgroup.supportedOperations & row.subgroupOperations) == row.subgroupOperations;
    offered[uint32_t(row.feature)] = on;
  }
  for (const DeviceFeature f : leftOff) offered[uint32_t(f)] = false;
  pairRayTracing(offered);
  return offered;
}

void requestFeatures(vk::PhysicalDevice physical, const std::vector<DeviceFeature>& leftOff,
                     FeatureChain& chain, std::vector<std::string>& extensions) {
  std::vector<std::string> offeredExtensions;
  for (const vk::ExtensionProperties& e : physical.enumerateDeviceExtensionProperties())
    offeredExtensions.emplace_back(e.extensionName.data());
  const FeatureChain offeredChain =
      physical.getFeatures2<vk::PhysicalDeviceFeatures2, vk::PhysicalDeviceVulkan12Features,
                            vk::PhysicalDeviceVulkan13Features, vk::PhysicalDeviceAccelerationStructureFeaturesKHR,
                            vk::PhysicalDeviceRayQueryFeaturesKHR>();
  const auto subgroup = physical.getProperties2<vk::PhysicalDeviceProperties2, vk::PhysicalDeviceSubgroupProperties>()
                            .get<vk::PhysicalDeviceSubgroupProperties>();
  const std::array<bool, kDeviceFeatureCount> wanted =
      offeredFeatures(offeredChain, offeredExtensions, subgroup, leftOff);

  const FeatureChain fresh;
  chain = fresh;
  extensions.clear();
  const auto& core = offeredChain.get<vk::PhysicalDeviceFeatures2>().features;
  auto& enabledCore = chain.get<vk::PhysicalDeviceFeatures2>().features;
  enabledCore.shaderStorageImageExtendedFormats = core.shaderStorageImageExtendedFormats;
  enabledCore.fragmentStoresAndAtomics = core.fragmentStoresAndAtomics;
  // glslc's Vulkan 1.3 SPIR-V declares work-group sizes with LocalSizeId (maintenance4).
  chain.get<vk::PhysicalDeviceVulkan13Features>().setDynamicRendering(true).setSynchronization2(true).setMaintenance4(
      true);
  for (const DeviceFeatureRow& row : deviceFeatureTable()) {
    if (!wanted[uint32_t(row.feature)]) continue;
    if (row.flag) *row.flag(chain) = true;
    for (const char* extension : row.extensions)
      if (extension) extensions.emplace_back(extension);
  }
  if (!wanted[uint32_t(F::RayQuery)]) {
    chain.unlink<vk::PhysicalDeviceAccelerationStructureFeaturesKHR>();
    chain.unlink<vk::PhysicalDeviceRayQueryFeaturesKHR>();
  }
}

std::vector<DeviceFeature> parseDisabledFeatures(const std::vector<std::string>& names) {
  std::vector<DeviceFeature> features;
  for (const std::string& name : names) {
    const std::optional<DeviceFeature> feature = parseDeviceFeature(name);
    if (!feature)
      throw InputError(input::kDisabledFeature,
                       fmt::format("unknown feature '{}'; known: {}", name, fmt::join(deviceFeatureNames(), ", ")));
    features.push_back(*feature);
  }
  return features;
}

}  // namespace sombra::gpu
