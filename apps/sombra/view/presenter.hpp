#pragma once
// Presentation of the viewer: its own Vulkan instance and device on the window's surface, kept
// apart from the renderer's headless device. Each frame copies an RGB image into the swapchain
// image, draws Dear ImGui over it and presents; a frame can be read back as the screenshot.
// Uses the Vulkan C API, the one Dear ImGui's Vulkan backend takes.
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <vulkan/vulkan.h>

#include "sombra/image/image.hpp"

struct GLFWwindow;
struct ImDrawData;

namespace sombra::cli::view {

class Presenter {
 public:
  // Creates the instance, surface, device, swapchain and Dear ImGui's Vulkan backend (the ImGui
  // context and its GLFW backend must exist). Throws std::runtime_error naming what is missing.
  explicit Presenter(GLFWwindow* window);
  ~Presenter();
  Presenter(const Presenter&) = delete;
  Presenter& operator=(const Presenter&) = delete;

  // The swapchain's size, that of the window's framebuffer when it was last made.
  uint32_t width() const { return extent_.width; }
  uint32_t height() const { return extent_.height; }
  const char* deviceName() const { return deviceName_.c_str(); }

  // Presents `image` (RGB, drawn from the top-left corner; what it does not cover is black) with
  // `drawData` over it (null: nothing). Remakes the swapchain when the window's size changed.
  // Returns nothing for a frame skipped (window minimized, swapchain out of date), else the
  // presented pixels as RGB with `capture` and an empty image without.
  std::optional<Image> present(const Image& image, ImDrawData* drawData, bool capture);

 private:
  void createSwapchain();
  void destroySwapchain();
  void recordFrame(VkCommandBuffer cmd, uint32_t imageIndex, const Image& image, ImDrawData* drawData, bool capture);

  GLFWwindow* window_;
  VkInstance instance_ = VK_NULL_HANDLE;
  VkSurfaceKHR surface_ = VK_NULL_HANDLE;
  VkPhysicalDevice physical_ = VK_NULL_HANDLE;
  std::string deviceName_;
  uint32_t queueFamily_ = 0;
  VkDevice device_ = VK_NULL_HANDLE;
  VkQueue queue_ = VK_NULL_HANDLE;
  VkSurfaceFormatKHR format_{};
  VkRenderPass renderPass_ = VK_NULL_HANDLE;
  VkDescriptorPool descriptorPool_ = VK_NULL_HANDLE;
  VkCommandPool commandPool_ = VK_NULL_HANDLE;
  VkCommandBuffer commandBuffer_ = VK_NULL_HANDLE;
  VkFence frameFence_ = VK_NULL_HANDLE;
  VkSemaphore imageAcquired_ = VK_NULL_HANDLE;

  VkSwapchainKHR swapchain_ = VK_NULL_HANDLE;
  VkExtent2D extent_{};
  bool readable_ = false;  // the swapchain images are transfer sources: screenshots work
  uint32_t minImageCount_ = 2;
  std::vector<VkImage> images_;
  std::vector<VkImageView> views_;
  std::vector<VkFramebuffer> framebuffers_;
  std::vector<VkSemaphore> renderFinished_;  // per swapchain image: presentation waits on it

  // Host-visible buffers of width * height BGRA/RGBA texels: upload of the image, read-back.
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
