#pragma once
// What every shadow method is, as data: its family, whether its mask is exact, what it needs of a
// Vulkan device, which options it takes and about how much memory it uses. The CLI, `sombra
// methods` and the renderer decide from these traits alone what runs where and which options apply.
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "sombra/gpu/method_options.hpp"

namespace sombra::gpu {

// The optional device capabilities methods need; anything else a method uses is core Vulkan 1.3.
enum class DeviceFeature : uint32_t {
  RayQuery,
  AccelerationStructure,
  BufferDeviceAddress,
  DepthClamp,
  ShaderClipDistance,
  GeometryShader,
  TessellationShader,
  SubgroupBallot,
  SubgroupArithmetic,
  ConservativeRasterization,  // VK_EXT_conservative_rasterization (ofts' rasterization path)
};
// How many there are: the last enumerator + 1. Each has its row in one table (names, extensions,
// where Vulkan says it is there; gpu/src/device_features.cpp), which a compile-time check keeps complete.
inline constexpr uint32_t kDeviceFeatureCount = uint32_t(DeviceFeature::ConservativeRasterization) + 1;

// Every feature, in the order of the enum.
const std::vector<DeviceFeature>& deviceFeatures();
// The name DeviceOptions::disabledFeatures and error messages use: "rayQuery", "depthClamp", ...
const char* featureName(DeviceFeature feature);
// The names of deviceFeatures(), in order.
const std::vector<std::string>& deviceFeatureNames();
std::optional<DeviceFeature> parseDeviceFeature(const std::string& name);

enum class MethodFamily { Reference, RayTraced, ShadowVolume, ShadowMap, ViewSampleHierarchy, ShadowPlaneTree, LightSpaceGrid };
// "reference", "ray-traced", "shadow-volume", "shadow-map", "view-sample-hierarchy", "shadow-plane-tree",
// "light-space-grid"
const char* familyName(MethodFamily family);

// The size of a scene and view as a memory estimate needs it.
struct WorkloadSize {
  uint64_t triangles = 0;
  uint64_t positions = 0;  // as stored (not welded)
  uint32_t width = 0, height = 0;
};

struct MethodTraits {
  Method method = Method::RtCpu;
  std::string name;  // methodName(method)
  MethodFamily family = MethodFamily::ShadowVolume;
  bool precise = true;   // the mask equals the exact reference off shadow boundaries
  bool onDevice = true;  // false: runs on the CPU and needs no Vulkan device (rt-cpu)
  std::vector<DeviceFeature> features;  // every one is required
  std::vector<MethodOption> options;    // the options it takes; any other is an error
  // Bytes of the method's own buffers and images (without the shared G-buffer), within a factor
  // of about two on manifold scenes; 0 for CPU methods.
  uint64_t (*memoryEstimate)(const WorkloadSize& size) = nullptr;
  // What Session::updatePositions() does for the method (moved positions, same triangles), in
  // words: `sombra methods` shows it.
  std::string positionUpdate;

  bool takes(MethodOption option) const;
  // Counts shadow volumes in the stencil buffer (takes MethodOption::Counting).
  bool stencil() const { return takes(MethodOption::Counting); }
};

// rt-cpu, then every Vulkan method, in the order `sombra methods` lists them.
const std::vector<MethodTraits>& methodTraits();
// The names of methodTraits(), in order.
const std::vector<std::string>& methodNames();
// The traits of `method`: methodTraits()[uint32_t(method)].
const MethodTraits& findMethod(Method method);
// Throws InputError(input::kMethod, ...) listing the known methods when `name` is none of them.
const MethodTraits& findMethod(const std::string& name);

}  // namespace sombra::gpu
