#pragma once
// Presentation of the viewer on the one Vulkan device it shares with the renderer: the presenter
// creates the instance (the window's surface extensions, Vulkan 1.3) and a device that presents to
// the window and has what sombra asks for (gpu::DeviceRequest); sombra renders on it through
// gpu::ExternalDevice. A frame is either recorded on that device (sombra's shaded image, blitted
// into the swapchain image: no copy through the CPU) or an RGB image in host memory, uploaded (the
// CPU-made frames of rt-cpu and those the CPU drew overlays on). Dear ImGui is drawn over it; a
// frame can be read back as the screenshot. Uses the Vulkan C API, the one Dear ImGui's Vulkan
// backend takes (and no vulkan.hpp, whose classes would have to match sombra's build: host_frame).
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include <vulkan/vulkan.h>

#include "sombra/gpu/device_request.hpp"
#include "sombra/gpu/renderer.hpp"
#include "sombra/image/image.hpp"

struct GLFWwindow;
struct ImDrawData;

namespace sombra::cli::view {

struct PresenterOptions {
  std::string deviceName;                     // as gpu::DeviceOptions::deviceName
  std::vector<std::string> disabledFeatures;  // handed to sombra (ExternalDevice::disabledFeatures)
  // VK_LAYER_KHRONOS_validation with synchronization validation on the instance: the errors of
  // sombra's and the presenter's commands alike (validationErrors()).
  bool validation = false;
};

// The frames presented so far by each path: recorded on the device and blitted, or uploaded from
// host memory (the frames the renderer read back there are FrameSource::readbacks()).
struct PresentCounts {
  uint64_t deviceFrames = 0;
  uint64_t hostUploads = 0;
};

// A frame made on the device: records its work into `cmd` (submitted to the presenter's queue
// before the blit) and names the image to show, RGBA8, in GENERAL, its writes visible to transfer
// reads (gpu::RecordTargets::shade's defaults).
using DeviceFrame = std::function<gpu::ShadedImage(VkCommandBuffer cmd)>;

class Presenter {
 public:
  // Creates the instance, surface, device, swapchain and Dear ImGui's Vulkan backend (the ImGui
  // context and its GLFW backend must exist). Throws std::runtime_error naming what is missing,
  // InputError(--device) when no device that presents matches options.deviceName.
  Presenter(GLFWwindow* window, const PresenterOptions& options);
  ~Presenter();
  Presenter(const Presenter&) = delete;
  Presenter& operator=(const Presenter&) = delete;

  // The presenter's device for gpu::Renderer(ExternalDevice); the renderer must go first.
  gpu::ExternalDevice externalDevice() const;

  // The swapchain's size, that of the window's framebuffer when it was last made.
  uint32_t width() const { return extent_.width; }
  uint32_t height() const { return extent_.height; }
  const char* deviceName() const { return deviceName_.c_str(); }

  // Presents `image` (RGB in host memory, uploaded; drawn from the top-left corner, what it does
  // not cover is black) with `drawData` over it (null: nothing). Remakes the swapchain when the
  // window's size changed. Returns nothing for a frame skipped (window minimized, swapchain out of
  // date), else the presented pixels as RGB with `capture` and an empty image without.
  std::optional<Image> present(const Image& image, ImDrawData* drawData, bool capture);
  // As present(image, ...) with a frame recorded on the device and blitted: nothing crosses the
  // CPU (but the screenshot with `capture`).
  std::optional<Image> present(const DeviceFrame& frame, ImDrawData* drawData, bool capture);

  const PresentCounts& counts() const { return counts_; }
  // GPU time of the last presented frame, its recorded work, blit and panel, in ms.
  double frameGpuMs() const { return frameGpuMs_; }
  uint64_t validationErrors() const { return validationErrors_; }
  const std::string& firstValidationMessage() const { return firstValidationMessage_; }

 private:
  struct Source {
    const Image* image = nullptr;         // host frames
    const DeviceFrame* frame = nullptr;  // device frames
  };
  std::optional<Image> present(const Source& source, ImDrawData* drawData, bool capture);
  void createSwapchain();
  void destroySwapchain();
  void recordFrame(VkCommandBuffer cmd, uint32_t imageIndex, const Source& source, ImDrawData* drawData, bool capture);
  void upload(VkCommandBuffer cmd, VkImage target, const Image& image);
  void blit(VkCommandBuffer cmd, VkImage target, const gpu::ShadedImage& source);
  static VkBool32 VKAPI_CALL countValidation(VkDebugUtilsMessageSeverityFlagBitsEXT severity,
                                             VkDebugUtilsMessageTypeFlagsEXT types,
                                             const VkDebugUtilsMessengerCallbackDataEXT* data, void* presenter);

  GLFWwindow* window_;
  VkInstance instance_ = VK_NULL_HANDLE;
  VkDebugUtilsMessengerEXT messenger_ = VK_NULL_HANDLE;
  uint64_t validationErrors_ = 0;
  std::string firstValidationMessage_;
  VkSurfaceKHR surface_ = VK_NULL_HANDLE;
  VkPhysicalDevice physical_ = VK_NULL_HANDLE;
  std::string deviceName_;
  uint32_t queueFamily_ = 0;
  std::optional<gpu::DeviceRequest> request_;  // the features the device was made with, for sombra
  std::vector<std::string> disabledFeatures_;
  VkDevice device_ = VK_NULL_HANDLE;
  VkQueue queue_ = VK_NULL_HANDLE;
  VkSurfaceFormatKHR format_{};
  VkRenderPass renderPass_ = VK_NULL_HANDLE;
  VkDescriptorPool descriptorPool_ = VK_NULL_HANDLE;
  VkCommandPool commandPool_ = VK_NULL_HANDLE;
  VkCommandBuffer commandBuffer_ = VK_NULL_HANDLE;
  VkFence frameFence_ = VK_NULL_HANDLE;
  VkSemaphore imageAcquired_ = VK_NULL_HANDLE;
  VkQueryPool timestamps_ = VK_NULL_HANDLE;  // the frame's first and last timestamp
  float timestampPeriod_ = 1.0f;
  double frameGpuMs_ = 0.0;
  PresentCounts counts_;

  VkSwapchainKHR swapchain_ = VK_NULL_HANDLE;
  VkExtent2D extent_{};
  bool readable_ = false;  // the swapchain images are transfer sources: screenshots work
  uint32_t minImageCount_ = 2;
  std::vector<VkImage> images_;
  std::vector<VkImageView> views_;
  std::vector<VkFramebuffer> framebuffers_;
  std::vector<VkSemaphore> renderFinished_;  // per swapchain image: presentation waits on it

  // Host-visible buffers of width * height BGRA/RGBA texels: upload of host frames, read-back.
  struct HostBuffer {
    VkBuffer buffer = VK_NULL_HANDLE;
    VkDeviceMemory memory = VK_NULL_HANDLE;
    uint8_t* data = nullptr;
  };
  HostBuffer createHostBuffer(VkDeviceSize bytes, VkBufferUsageFlags usage);
  void destroyHostBuffer(HostBuffer& buffer);
  HostBuffer upload_, readback_;
};

}  // namespace sombra::cli::view
