// The renderer on a device the caller made (a host renderer embedding sombra): the same masks as
// on sombra's own device, only the features the caller enabled, and the caller's device left
// alive and usable after the renderer is gone.
#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <vulkan/vulkan_raii.hpp>

#include "gpu_test_renderer.hpp"
#include "sombra/scene/load.hpp"
#include "sombra/util/error.hpp"

namespace sombra {
namespace {

constexpr uint32_t kSize = 96;

// Counts the validation errors of the host's instance: sombra using a feature the host did not
// enable is one.
VKAPI_ATTR VkBool32 VKAPI_CALL countError(VkDebugUtilsMessageSeverityFlagBitsEXT severity,
                                          VkDebugUtilsMessageTypeFlagsEXT, const VkDebugUtilsMessengerCallbackDataEXT* data,
                                          void* user) {
  if (severity & VK_DEBUG_UTILS_MESSAGE_SEVERITY_ERROR_BIT_EXT) {
    ++*static_cast<int*>(user);
    ADD_FAILURE() << data->pMessage;
  }
  return VK_FALSE;
}

// What a host renderer would do: its own validated instance and device, with the features it chose.
struct HostDevice {
  vk::raii::Context context;
  int validationErrors = 0;
  vk::raii::Instance instance{nullptr};
  vk::raii::DebugUtilsMessengerEXT messenger{nullptr};
  vk::raii::PhysicalDevice physical{nullptr};
  vk::raii::Device device{nullptr};
  uint32_t family = 0;
  vk::StructureChain<vk::PhysicalDeviceFeatures2, vk::PhysicalDeviceVulkan12Features, vk::PhysicalDeviceVulkan13Features,
                     vk::PhysicalDeviceAccelerationStructureFeaturesKHR, vk::PhysicalDeviceRayQueryFeaturesKHR>
      enabled;
  std::vector<std::string> extensions;

  // rayTracing: enable acceleration structures and ray queries; vulkan13: dynamicRendering,
  // synchronization2 and maintenance4.
  HostDevice(bool rayTracing, bool vulkan13) {
    setenv("XDG_RUNTIME_DIR", "/tmp/sombra-runtime", 0);
    std::filesystem::create_directories(std::getenv("XDG_RUNTIME_DIR"));
    const vk::ApplicationInfo app("host", 1, "host", 1, VK_API_VERSION_1_3);
    const std::vector<const char*> layers = {"VK_LAYER_KHRONOS_validation"};
    const std::vector<const char*> instanceExtensions = {VK_EXT_DEBUG_UTILS_EXTENSION_NAME};
    instance = vk::raii::Instance(context, vk::InstanceCreateInfo({}, &app, layers, instanceExtensions));
    using Severity = vk::DebugUtilsMessageSeverityFlagBitsEXT;
    using Type = vk::DebugUtilsMessageTypeFlagBitsEXT;
    messenger = vk::raii::DebugUtilsMessengerEXT(
        instance, vk::DebugUtilsMessengerCreateInfoEXT({}, Severity::eError, Type::eGeneral | Type::eValidation,
                                                       &countError, &validationErrors));
    physical = std::move(vk::raii::PhysicalDevices(instance).front());
    const auto families = physical.getQueueFamilyProperties();
    while ((families[family].queueFlags & vk::QueueFlagBits::eGraphics) == vk::QueueFlags()) ++family;
    auto& core = enabled.get<vk::PhysicalDeviceFeatures2>().features;
    core.geometryShader = core.tessellationShader = core.depthClamp = core.shaderClipDistance =
        core.shaderStorageImageExtendedFormats = true;
    enabled.get<vk::PhysicalDeviceVulkan12Features>().bufferDeviceAddress = rayTracing;
    enabled.get<vk::PhysicalDeviceVulkan13Features>().setDynamicRendering(vulkan13).setSynchronization2(vulkan13).setMaintenance4(vulkan13);
    enabled.get<vk::PhysicalDeviceAccelerationStructureFeaturesKHR>().accelerationStructure = rayTracing;
    enabled.get<vk::PhysicalDeviceRayQueryFeaturesKHR>().rayQuery = rayTracing;
    if (rayTracing)
      extensions = {VK_KHR_ACCELERATION_STRUCTURE_EXTENSION_NAME, VK_KHR_DEFERRED_HOST_OPERATIONS_EXTENSION_NAME,
                    VK_KHR_RAY_QUERY_EXTENSION_NAME};
    std::vector<const char*> names;
    for (const std::string& e : extensions) names.push_back(e.c_str());
    const float priority = 1.0f;
    const vk::DeviceQueueCreateInfo queue({}, family, 1, &priority);
    vk::DeviceCreateInfo info({}, queue, {}, names);
    info.pNext = &enabled.get<vk::PhysicalDeviceFeatures2>();
    device = vk::raii::Device(physical, info);
  }

  gpu::ExternalDevice external() const {
    gpu::ExternalDevice e;
    e.instance = *instance;
    e.physicalDevice = *physical;
    e.device = *device;
    e.queueFamily = family;
    e.enabledFeatures = &static_cast<const VkPhysicalDeviceFeatures2&>(enabled.get<vk::PhysicalDeviceFeatures2>());
    e.enabledExtensions = extensions;
    return e;
  }
};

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
  EXPECT_EQ(host.validationErrors, 0);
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
  EXPECT_EQ(host.validationErrors, 0);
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
