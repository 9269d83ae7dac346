#pragma once
// What a host renderer embedding sombra does: its own validated instance and device, with the
// features it chose, and a messenger that keeps the validation errors it reports.
#include <cstdlib>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include <vulkan/vulkan_raii.hpp>

#include "sombra/gpu/device_request.hpp"
#include "sombra/gpu/renderer.hpp"

namespace sombra::test {

struct HostDevice {
  vk::raii::Context context;
  std::vector<std::string> validationErrors;  // the error messages of the host's instance
  vk::raii::Instance instance{nullptr};
  vk::raii::DebugUtilsMessengerEXT messenger{nullptr};
  vk::raii::PhysicalDevice physical{nullptr};
  vk::raii::Device device{nullptr};
  uint32_t family = 0;
  std::optional<gpu::DeviceRequest> request;  // what the device was created with

  // What sombra asks for (DeviceRequest), less: without rayTracing acceleration structures, ray
  // queries and device addresses; without vulkan13 dynamicRendering, synchronization2 and
  // maintenance4; and those in `leftOff`. synchronizationValidation: every hazard is an error.
  HostDevice(bool rayTracing, bool vulkan13, bool synchronizationValidation = false,
             std::vector<gpu::DeviceFeature> leftOff = {}) {
    setenv("XDG_RUNTIME_DIR", "/tmp/sombra-runtime", 0);
    std::filesystem::create_directories(std::getenv("XDG_RUNTIME_DIR"));
    const vk::ApplicationInfo app("host", 1, "host", 1, VK_API_VERSION_1_3);
    const std::vector<const char*> layers = {"VK_LAYER_KHRONOS_validation"};
    const std::vector<const char*> instanceExtensions = {VK_EXT_DEBUG_UTILS_EXTENSION_NAME};
    const std::vector<vk::ValidationFeatureEnableEXT> enables = {vk::ValidationFeatureEnableEXT::eSynchronizationValidation};
    const vk::ValidationFeaturesEXT validationFeatures(enables, {});
    vk::InstanceCreateInfo info({}, &app, layers, instanceExtensions);
    if (synchronizationValidation) info.pNext = &validationFeatures;
    instance = vk::raii::Instance(context, info);
    using Severity = vk::DebugUtilsMessageSeverityFlagBitsEXT;
    using Type = vk::DebugUtilsMessageTypeFlagBitsEXT;
    messenger = vk::raii::DebugUtilsMessengerEXT(
        instance, vk::DebugUtilsMessengerCreateInfoEXT({}, Severity::eError, Type::eGeneral | Type::eValidation,
                                                       &keepError, &validationErrors));
    physical = std::move(vk::raii::PhysicalDevices(instance).front());
    const auto families = physical.getQueueFamilyProperties();
    while ((families[family].queueFlags & vk::QueueFlagBits::eGraphics) == vk::QueueFlags()) ++family;
    using F = gpu::DeviceFeature;
    if (!rayTracing) leftOff.insert(leftOff.end(), {F::RayQuery, F::AccelerationStructure, F::BufferDeviceAddress});
    request.emplace(*physical, leftOff);
    if (!vulkan13) request->vulkan13().dynamicRendering = request->vulkan13().synchronization2 =
                       request->vulkan13().maintenance4 = VK_FALSE;
    const std::vector<const char*> names = request->extensionNames();
    const float priority = 1.0f;
    const vk::DeviceQueueCreateInfo queue({}, family, 1, &priority);
    vk::DeviceCreateInfo deviceInfo({}, queue, {}, names);
    deviceInfo.pNext = request->features();
    device = vk::raii::Device(physical, deviceInfo);
  }

  gpu::ExternalDevice external() const {
    gpu::ExternalDevice e;
    e.instance = *instance;
    e.physicalDevice = *physical;
    e.device = *device;
    e.queueFamily = family;
    e.enabledFeatures = request->features();
    e.enabledExtensions = request->extensions();
    return e;
  }

  // The validation errors so far, one a line.
  std::string errorText() const {
    std::string text;
    for (const std::string& e : validationErrors) text += e + "\n";
    return text;
  }

 private:
  static VKAPI_ATTR VkBool32 VKAPI_CALL keepError(VkDebugUtilsMessageSeverityFlagBitsEXT severity,
                                                  VkDebugUtilsMessageTypeFlagsEXT,
                                                  const VkDebugUtilsMessengerCallbackDataEXT* data, void* user) {
    if (severity & VK_DEBUG_UTILS_MESSAGE_SEVERITY_ERROR_BIT_EXT)
      static_cast<std::vector<std::string>*>(user)->push_back(data->pMessage);
    return VK_FALSE;
  }
};

}  // namespace sombra::test
