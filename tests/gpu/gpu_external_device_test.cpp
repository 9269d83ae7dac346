// The renderer on a device the caller made (a host renderer embedding sombra): the same masks as
// on sombra's own device, only the features the caller enabled, and the caller's device left
// alive and usable after the renderer is gone.
#include <algorithm>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <vulkan/vulkan_raii.hpp>

#include "gpu_test_renderer.hpp"
#include "host_device.hpp"
#include "sombra/scene/load.hpp"
#include "sombra/util/error.hpp"

namespace sombra {
namespace {

constexpr uint32_t kSize = 96;

using test::HostDevice;

TEST(GpuExternalDevice, SameMasksAsOwnDeviceAndDeviceSurvives) {
  gpu::Renderer& own = test::validatedRenderer();
  HostDevice host(true, true);
  const Scene scene = loadScene("default");
  {
    gpu::Renderer renderer(host.external());
    EXPECT_EQ(renderer.deviceName(), own.deviceName());
    for (const std::string method : {"rt", "cssv", "hssv", "ptsv"}) {
      SCOPED_TRACE(method);
      const gpu::Rendering mine = renderer.render(scene, kSize, kSize, test::singleFrame(method));
      const gpu::Rendering reference = own.render(scene, kSize, kSize, test::singleFrame(method));
      EXPECT_EQ(mine.masks, reference.masks);
      EXPECT_EQ(mine.shaded.pixels, reference.shaded.pixels);
    }
    gpu::Session session = renderer.open(scene, kSize, kSize, test::singleFrame("cssv"));
    EXPECT_EQ(session.render(gpu::FrameView{scene.camera, {scene.light}}).masks,
              own.render(scene, kSize, kSize, test::singleFrame("cssv")).masks);
  }
  // The caller's device is still there and works: a buffer made and bound on it.
  host.device.waitIdle();
  const vk::raii::Buffer buffer(host.device, vk::BufferCreateInfo({}, 256, vk::BufferUsageFlagBits::eStorageBuffer));
  EXPECT_GE(buffer.getMemoryRequirements().size, 256u);
  test::expectNoValidationErrors(own);
  EXPECT_TRUE(host.validationErrors.empty()) << host.errorText();
}

TEST(GpuExternalDevice, UsesOnlyTheFeaturesTheCallerEnabled) {
  HostDevice host(false, true);
  gpu::Renderer renderer(host.external());
  EXPECT_EQ(renderer.missingFeatures(gpu::findMethod("rt")).size(), 3u);  // rayQuery, AS, device address
  try {
    renderer.render(loadScene("default"), kSize, kSize, test::singleFrame("rt"));
    ADD_FAILURE() << "rt rendered without ray queries";
  } catch (const UnsupportedError& e) {
    EXPECT_NE(std::string(e.what()).find("needs rayQuery"), std::string::npos) << e.what();
  }
  EXPECT_TRUE(renderer.missingFeatures(gpu::findMethod("cssv")).empty());
  EXPECT_EQ(renderer.render(loadScene("default"), kSize, kSize, test::singleFrame("cssv")).masks.size(), 1u);
  EXPECT_TRUE(host.validationErrors.empty()) << host.errorText();
}

// A host that creates its device with DeviceRequest gets every method sombra's own device runs;
// each feature it leaves off is missing for the methods that need it (but the subgroup operations,
// which a device has or not: ExternalDevice::disabledFeatures turns those off).
TEST(GpuExternalDevice, DeviceRequestGivesWhatSombrasOwnDeviceHas) {
  gpu::Renderer& own = test::validatedRenderer();
  HostDevice host(true, true);
  gpu::Renderer renderer(host.external());
  for (const gpu::MethodTraits& method : gpu::methodTraits())
    EXPECT_EQ(renderer.missingFeatures(method), own.missingFeatures(method)) << method.name;
  // The features that are bits of the device's feature structures are there exactly where the
  // physical device offers them.
  const auto offered = host.physical.getFeatures2<vk::PhysicalDeviceFeatures2, vk::PhysicalDeviceVulkan12Features>();
  const vk::PhysicalDeviceFeatures& core = offered.get<vk::PhysicalDeviceFeatures2>().features;
  const auto& v12 = offered.get<vk::PhysicalDeviceVulkan12Features>();
  using F = gpu::DeviceFeature;
  for (const auto& [feature, on] : {std::pair{F::DepthClamp, bool(core.depthClamp)},
                                    std::pair{F::ShaderClipDistance, bool(core.shaderClipDistance)},
                                    std::pair{F::GeometryShader, bool(core.geometryShader)},
                                    std::pair{F::TessellationShader, bool(core.tessellationShader)},
                                    std::pair{F::BufferDeviceAddress, bool(v12.bufferDeviceAddress)}}) {
    gpu::MethodTraits needing;
    needing.features = {feature};
    EXPECT_EQ(renderer.missingFeatures(needing).empty(), on) << gpu::featureName(feature);
  }
  for (const gpu::DeviceFeature feature : gpu::deviceFeatures()) {
    if (feature == gpu::DeviceFeature::SubgroupBallot || feature == gpu::DeviceFeature::SubgroupArithmetic) continue;
    SCOPED_TRACE(gpu::featureName(feature));
    HostDevice lacking(true, true, false, {feature});
    gpu::Renderer without(lacking.external());
    for (const gpu::MethodTraits& method : gpu::methodTraits()) {
      const std::vector<gpu::DeviceFeature> missing = without.missingFeatures(method);
      const bool needs = std::find(method.features.begin(), method.features.end(), feature) != method.features.end();
      EXPECT_EQ(std::find(missing.begin(), missing.end(), feature) != missing.end(), needs) << method.name;
    }
  }
}

TEST(GpuExternalDevice, RejectsDeviceWithoutVulkan13Features) {
  HostDevice host(false, false);
  try {
    gpu::Renderer renderer(host.external());
    ADD_FAILURE() << "a device without synchronization2 was taken";
  } catch (const UnsupportedError& e) {
    EXPECT_NE(std::string(e.what()).find("dynamicRendering"), std::string::npos) << e.what();
  }
  gpu::ExternalDevice none;
  EXPECT_THROW(gpu::Renderer{none}, std::invalid_argument);
}

}  // namespace
}  // namespace sombra
