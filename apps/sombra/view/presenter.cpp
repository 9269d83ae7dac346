#include "presenter.hpp"

#include <algorithm>
#include <cstring>
#include <stdexcept>

#include <GLFW/glfw3.h>
#include <fmt/format.h>
#include <imgui.h>
#include <imgui_impl_vulkan.h>

#include "sombra/util/error.hpp"

namespace sombra::cli::view {
namespace {

void check(VkResult result, const char* what) {
  if (result != VK_SUCCESS) throw std::runtime_error(fmt::format("view: {} failed (VkResult {})", what, int(result)));
}

void checkImGui(VkResult result) { check(result, "Dear ImGui's Vulkan backend"); }

// Byte order of the swapchain's texels: the image is written as-is (UNORM, no sRGB conversion),
// so what is presented is byte for byte what the renderer shaded.
bool isBgra(VkFormat format) { return format == VK_FORMAT_B8G8R8A8_UNORM; }

void imageBarrier(VkCommandBuffer cmd, VkImage image, VkImageLayout from, VkImageLayout to, VkPipelineStageFlags srcStage,
                  VkAccessFlags srcAccess, VkPipelineStageFlags dstStage, VkAccessFlags dstAccess) {
  VkImageMemoryBarrier barrier{};
  barrier.sType = VK_STRUCTURE_TYPE_IMAGE_MEMORY_BARRIER;
  barrier.srcAccessMask = srcAccess;
  barrier.dstAccessMask = dstAccess;
  barrier.oldLayout = from;
  barrier.newLayout = to;
  barrier.srcQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED;
  barrier.dstQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED;
  barrier.image = image;
  barrier.subresourceRange = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 1, 0, 1};
  vkCmdPipelineBarrier(cmd, srcStage, dstStage, 0, 0, nullptr, 0, nullptr, 1, &barrier);
}

}  // namespace

VkBool32 VKAPI_CALL Presenter::countValidation(VkDebugUtilsMessageSeverityFlagBitsEXT severity,
                                                VkDebugUtilsMessageTypeFlagsEXT, const VkDebugUtilsMessengerCallbackDataEXT* data,
                                                void* presenter) {
  if (!(severity & VK_DEBUG_UTILS_MESSAGE_SEVERITY_ERROR_BIT_EXT)) return VK_FALSE;
  auto* self = static_cast<Presenter*>(presenter);
  if (self->validationErrors_++ == 0) self->firstValidationMessage_ = data->pMessage ? data->pMessage : "";
  return VK_FALSE;
}

Presenter::Presenter(GLFWwindow* window, const PresenterOptions& options)
    : window_(window), disabledFeatures_(options.disabledFeatures) {
  uint32_t glfwExtensionCount = 0;
  const char** glfwExtensions = glfwGetRequiredInstanceExtensions(&glfwExtensionCount);
  if (!glfwExtensions) throw std::runtime_error("view: this display has no Vulkan surface support (GLFW found no surface extension)");
  std::vector<const char*> extensions(glfwExtensions, glfwExtensions + glfwExtensionCount);
  std::vector<const char*> layers;
  const char* validationLayer = "VK_LAYER_KHRONOS_validation";
  if (options.validation) {
    uint32_t layerCount = 0;
    vkEnumerateInstanceLayerProperties(&layerCount, nullptr);
    std::vector<VkLayerProperties> available(layerCount);
    vkEnumerateInstanceLayerProperties(&layerCount, available.data());
    if (std::none_of(available.begin(), available.end(),
                     [&](const VkLayerProperties& l) { return std::strcmp(l.layerName, validationLayer) == 0; }))
      throw std::runtime_error(fmt::format("view: --validation needs {}, which is not installed", validationLayer));
    layers.push_back(validationLayer);
    extensions.push_back(VK_EXT_DEBUG_UTILS_EXTENSION_NAME);
  }
  VkApplicationInfo app{};
  app.sType = VK_STRUCTURE_TYPE_APPLICATION_INFO;
  app.pApplicationName = "sombra view";
  app.apiVersion = VK_API_VERSION_1_3;
  // Hazards between sombra's passes and the presenter's blit are errors like any other.
  const VkValidationFeatureEnableEXT enables[] = {VK_VALIDATION_FEATURE_ENABLE_SYNCHRONIZATION_VALIDATION_EXT};
  VkValidationFeaturesEXT validationFeatures{};
  validationFeatures.sType = VK_STRUCTURE_TYPE_VALIDATION_FEATURES_EXT;
  validationFeatures.enabledValidationFeatureCount = 1;
  validationFeatures.pEnabledValidationFeatures = enables;
  VkInstanceCreateInfo instanceInfo{};
  instanceInfo.sType = VK_STRUCTURE_TYPE_INSTANCE_CREATE_INFO;
  instanceInfo.pNext = options.validation ? &validationFeatures : nullptr;
  instanceInfo.pApplicationInfo = &app;
  instanceInfo.enabledLayerCount = uint32_t(layers.size());
  instanceInfo.ppEnabledLayerNames = layers.data();
  instanceInfo.enabledExtensionCount = uint32_t(extensions.size());
  instanceInfo.ppEnabledExtensionNames = extensions.data();
  check(vkCreateInstance(&instanceInfo, nullptr, &instance_), "vkCreateInstance with the window's surface extensions");
  if (options.validation) {
    VkDebugUtilsMessengerCreateInfoEXT messengerInfo{};
    messengerInfo.sType = VK_STRUCTURE_TYPE_DEBUG_UTILS_MESSENGER_CREATE_INFO_EXT;
    messengerInfo.messageSeverity = VK_DEBUG_UTILS_MESSAGE_SEVERITY_ERROR_BIT_EXT;
    messengerInfo.messageType = VK_DEBUG_UTILS_MESSAGE_TYPE_GENERAL_BIT_EXT | VK_DEBUG_UTILS_MESSAGE_TYPE_VALIDATION_BIT_EXT;
    messengerInfo.pfnUserCallback = countValidation;
    messengerInfo.pUserData = this;
    const auto create = reinterpret_cast<PFN_vkCreateDebugUtilsMessengerEXT>(
        vkGetInstanceProcAddr(instance_, "vkCreateDebugUtilsMessengerEXT"));
    check(create ? create(instance_, &messengerInfo, nullptr, &messenger_) : VK_ERROR_EXTENSION_NOT_PRESENT,
          "vkCreateDebugUtilsMessengerEXT");
  }
  check(glfwCreateWindowSurface(instance_, window_, nullptr, &surface_), "glfwCreateWindowSurface");

  // A Vulkan 1.3 device with a queue family that presents to the surface and does what sombra
  // needs (graphics, compute, timestamps); discrete or integrated GPUs first, else a CPU
  // (lavapipe); with options.deviceName the first whose name holds it.
  uint32_t count = 0;
  vkEnumeratePhysicalDevices(instance_, &count, nullptr);
  std::vector<VkPhysicalDevice> physicals(count);
  vkEnumeratePhysicalDevices(instance_, &count, physicals.data());
  int bestRank = -1;
  std::string names;
  for (VkPhysicalDevice physical : physicals) {
    VkPhysicalDeviceProperties properties;
    vkGetPhysicalDeviceProperties(physical, &properties);
    const std::string name = properties.deviceName;
    names += (names.empty() ? "" : ", ") + name;
    if (properties.apiVersion < VK_API_VERSION_1_3) continue;
    if (!options.deviceName.empty() && name.find(options.deviceName) == std::string::npos) continue;
    uint32_t families = 0;
    vkGetPhysicalDeviceQueueFamilyProperties(physical, &families, nullptr);
    std::vector<VkQueueFamilyProperties> familyProperties(families);
    vkGetPhysicalDeviceQueueFamilyProperties(physical, &families, familyProperties.data());
    const VkQueueFlags needed = VK_QUEUE_GRAPHICS_BIT | VK_QUEUE_COMPUTE_BIT;
    for (uint32_t f = 0; f < families; ++f) {
      VkBool32 presents = VK_FALSE;
      vkGetPhysicalDeviceSurfaceSupportKHR(physical, f, surface_, &presents);
      if (!presents || (familyProperties[f].queueFlags & needed) != needed || familyProperties[f].timestampValidBits == 0)
        continue;
      const int rank = properties.deviceType == VK_PHYSICAL_DEVICE_TYPE_DISCRETE_GPU     ? 2
                       : properties.deviceType == VK_PHYSICAL_DEVICE_TYPE_INTEGRATED_GPU ? 1
                                                                                         : 0;
      if (rank > bestRank) {
        bestRank = rank;
        physical_ = physical;
        queueFamily_ = f;
        deviceName_ = name;
        timestampPeriod_ = properties.limits.timestampPeriod;
      }
      break;
    }
  }
  if (!physical_) {
    if (!options.deviceName.empty())
      throw InputError("--device", fmt::format("no Vulkan 1.3 device that presents to this window matches '{}'; devices: {}",
                                               options.deviceName, names.empty() ? "none" : names));
    throw std::runtime_error(fmt::format(
        "view: no Vulkan 1.3 device presents to this window from a queue with graphics, compute and timestamps; devices: {}",
        names.empty() ? "none" : names));
  }

  // The device sombra renders on: every feature and extension it asks for, plus the swapchain.
  request_.emplace(physical_);
  std::vector<const char*> deviceExtensions = request_->extensionNames();
  deviceExtensions.push_back(VK_KHR_SWAPCHAIN_EXTENSION_NAME);
  const float priority = 1.0f;
  VkDeviceQueueCreateInfo queueInfo{};
  queueInfo.sType = VK_STRUCTURE_TYPE_DEVICE_QUEUE_CREATE_INFO;
  queueInfo.queueFamilyIndex = queueFamily_;
  queueInfo.queueCount = 1;
  queueInfo.pQueuePriorities = &priority;
  VkDeviceCreateInfo deviceInfo{};
  deviceInfo.sType = VK_STRUCTURE_TYPE_DEVICE_CREATE_INFO;
  deviceInfo.pNext = request_->features();
  deviceInfo.queueCreateInfoCount = 1;
  deviceInfo.pQueueCreateInfos = &queueInfo;
  deviceInfo.enabledExtensionCount = uint32_t(deviceExtensions.size());
  deviceInfo.ppEnabledExtensionNames = deviceExtensions.data();
  check(vkCreateDevice(physical_, &deviceInfo, nullptr, &device_), "vkCreateDevice with sombra's features and VK_KHR_swapchain");
  vkGetDeviceQueue(device_, queueFamily_, 0, &queue_);

  VkQueryPoolCreateInfo queryInfo{};
  queryInfo.sType = VK_STRUCTURE_TYPE_QUERY_POOL_CREATE_INFO;
  queryInfo.queryType = VK_QUERY_TYPE_TIMESTAMP;
  queryInfo.queryCount = 2;
  check(vkCreateQueryPool(device_, &queryInfo, nullptr, &timestamps_), "vkCreateQueryPool");

  uint32_t formatCount = 0;
  vkGetPhysicalDeviceSurfaceFormatsKHR(physical_, surface_, &formatCount, nullptr);
  std::vector<VkSurfaceFormatKHR> formats(formatCount);
  vkGetPhysicalDeviceSurfaceFormatsKHR(physical_, surface_, &formatCount, formats.data());
  const auto unorm = std::find_if(formats.begin(), formats.end(), [](const VkSurfaceFormatKHR& f) {
    return (f.format == VK_FORMAT_B8G8R8A8_UNORM || f.format == VK_FORMAT_R8G8B8A8_UNORM) &&
           f.colorSpace == VK_COLOR_SPACE_SRGB_NONLINEAR_KHR;
  });
  if (unorm == formats.end()) throw std::runtime_error("view: the surface offers no 8-bit UNORM RGBA or BGRA format");
  format_ = *unorm;
  VkFormatProperties formatProperties;
  vkGetPhysicalDeviceFormatProperties(physical_, format_.format, &formatProperties);
  if (!(formatProperties.optimalTilingFeatures & VK_FORMAT_FEATURE_BLIT_DST_BIT))
    throw std::runtime_error("view: the surface's format cannot be blitted to (no BLIT_DST feature): sombra's image cannot be shown");

  // ImGui draws over the copied image: the attachment is loaded, not cleared.
  VkAttachmentDescription attachment{};
  attachment.format = format_.format;
  attachment.samples = VK_SAMPLE_COUNT_1_BIT;
  attachment.loadOp = VK_ATTACHMENT_LOAD_OP_LOAD;
  attachment.storeOp = VK_ATTACHMENT_STORE_OP_STORE;
  attachment.stencilLoadOp = VK_ATTACHMENT_LOAD_OP_DONT_CARE;
  attachment.stencilStoreOp = VK_ATTACHMENT_STORE_OP_DONT_CARE;
  attachment.initialLayout = VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL;
  attachment.finalLayout = VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL;
  VkAttachmentReference colorRef{0, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL};
  VkSubpassDescription subpass{};
  subpass.pipelineBindPoint = VK_PIPELINE_BIND_POINT_GRAPHICS;
  subpass.colorAttachmentCount = 1;
  subpass.pColorAttachments = &colorRef;
  VkRenderPassCreateInfo passInfo{};
  passInfo.sType = VK_STRUCTURE_TYPE_RENDER_PASS_CREATE_INFO;
  passInfo.attachmentCount = 1;
  passInfo.pAttachments = &attachment;
  passInfo.subpassCount = 1;
  passInfo.pSubpasses = &subpass;
  check(vkCreateRenderPass(device_, &passInfo, nullptr, &renderPass_), "vkCreateRenderPass");

  VkDescriptorPoolSize poolSize{VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, 8};
  VkDescriptorPoolCreateInfo poolInfo{};
  poolInfo.sType = VK_STRUCTURE_TYPE_DESCRIPTOR_POOL_CREATE_INFO;
  poolInfo.flags = VK_DESCRIPTOR_POOL_CREATE_FREE_DESCRIPTOR_SET_BIT;
  poolInfo.maxSets = 8;
  poolInfo.poolSizeCount = 1;
  poolInfo.pPoolSizes = &poolSize;
  check(vkCreateDescriptorPool(device_, &poolInfo, nullptr, &descriptorPool_), "vkCreateDescriptorPool");

  VkCommandPoolCreateInfo commandPoolInfo{};

  commandPoolInfo.sType = VK_STRUCTURE_TYPE_COMMAND_POOL_CREATE_INFO;
  commandPoolInfo.flags = VK_COMMAND_POOL_CREATE_RESET_COMMAND_BUFFER_BIT;
  commandPoolInfo.queueFamilyIndex = queueFamily_;
  check(vkCreateCommandPool(device_, &commandPoolInfo, nullptr, &commandPool_), "vkCreateCommandPool");
  VkCommandBufferAllocateInfo allocInfo{};
  allocInfo.sType = VK_STRUCTURE_TYPE_COMMAND_BUFFER_ALLOCATE_INFO;
  allocInfo.commandPool = commandPool_;
  allocInfo.level = VK_COMMAND_BUFFER_LEVEL_PRIMARY;
  allocInfo.commandBufferCount = 1;
  check(vkAllocateCommandBuffers(device_, &allocInfo, &commandBuffer_), "vkAllocateCommandBuffers");
  VkFenceCreateInfo fenceInfo{};
  fenceInfo.sType = VK_STRUCTURE_TYPE_FENCE_CREATE_INFO;
  check(vkCreateFence(device_, &fenceInfo, nullptr, &frameFence_), "vkCreateFence");
  VkSemaphoreCreateInfo semaphoreInfo{};
  semaphoreInfo.sType = VK_STRUCTURE_TYPE_SEMAPHORE_CREATE_INFO;
  check(vkCreateSemaphore(device_, &semaphoreInfo, nullptr, &imageAcquired_), "vkCreateSemaphore");

  createSwapchain();

  ImGui_ImplVulkan_InitInfo init{};
  init.Instance = instance_;
  init.PhysicalDevice = physical_;
  init.Device = device_;
  init.QueueFamily = queueFamily_;
  init.Queue = queue_;
  init.DescriptorPool = descriptorPool_;
  init.MinImageCount = std::max(minImageCount_, 2u);
  init.ImageCount = std::max(uint32_t(images_.size()), init.MinImageCount);
  init.MSAASamples = VK_SAMPLE_COUNT_1_BIT;
  init.CheckVkResultFn = checkImGui;
  if (!ImGui_ImplVulkan_Init(&init, renderPass_)) throw std::runtime_error("view: Dear ImGui's Vulkan backend failed");

  VkCommandBufferBeginInfo begin{};

  begin.sType = VK_STRUCTURE_TYPE_COMMAND_BUFFER_BEGIN_INFO;
  begin.flags = VK_COMMAND_BUFFER_USAGE_ONE_TIME_SUBMIT_BIT;
  check(vkBeginCommandBuffer(commandBuffer_, &begin), "vkBeginCommandBuffer");
  ImGui_ImplVulkan_CreateFontsTexture(commandBuffer_);
  check(vkEndCommandBuffer(commandBuffer_), "vkEndCommandBuffer");
  VkSubmitInfo submit{};
  submit.sType = VK_STRUCTURE_TYPE_SUBMIT_INFO;
  submit.commandBufferCount = 1;
  submit.pCommandBuffers = &commandBuffer_;
  check(vkQueueSubmit(queue_, 1, &submit, frameFence_), "vkQueueSubmit (fonts)");
  check(vkWaitForFences(device_, 1, &frameFence_, VK_TRUE, UINT64_MAX), "vkWaitForFences");
  check(vkResetFences(device_, 1, &frameFence_), "vkResetFences");
  ImGui_ImplVulkan_DestroyFontUploadObjects();
}

Presenter::~Presenter() {
  vkDeviceWaitIdle(device_);
  ImGui_ImplVulkan_Shutdown();
  destroySwapchain();
  vkDestroySemaphore(device_, imageAcquired_, nullptr);
  vkDestroyFence(device_, frameFence_, nullptr);
  vkDestroyCommandPool(device_, commandPool_, nullptr);
  vkDestroyDescriptorPool(device_, descriptorPool_, nullptr);
  vkDestroyRenderPass(device_, renderPass_, nullptr);
  vkDestroyQueryPool(device_, timestamps_, nullptr);
  vkDestroyDevice(device_, nullptr);
  vkDestroySurfaceKHR(instance_, surface_, nullptr);
  if (messenger_) {
    const auto destroy = reinterpret_cast<PFN_vkDestroyDebugUtilsMessengerEXT>(
        vkGetInstanceProcAddr(instance_, "vkDestroyDebugUtilsMessengerEXT"));
    destroy(instance_, messenger_, nullptr);
  }
  vkDestroyInstance(instance_, nullptr);
}

gpu::ExternalDevice Presenter::externalDevice() const {
  gpu::ExternalDevice e;
  e.instance = instance_;
  e.physicalDevice = physical_;
  e.device = device_;
  e.queueFamily = queueFamily_;
  e.queueIndex = 0;
  e.enabledFeatures = request_->features();
  e.enabledExtensions = request_->extensions();
  e.disabledFeatures = disabledFeatures_;
  return e;
}

Presenter::HostBuffer Presenter::createHostBuffer(VkDeviceSize bytes, VkBufferUsageFlags usage) {
  HostBuffer b;
  VkBufferCreateInfo info{};
  info.sType = VK_STRUCTURE_TYPE_BUFFER_CREATE_INFO;
  info.size = bytes;
  info.usage = usage;
  check(vkCreateBuffer(device_, &info, nullptr, &b.buffer), "vkCreateBuffer");
  VkMemoryRequirements requirements;
  vkGetBufferMemoryRequirements(device_, b.buffer, &requirements);
  VkPhysicalDeviceMemoryProperties memory;
  vkGetPhysicalDeviceMemoryProperties(physical_, &memory);
  const VkMemoryPropertyFlags wanted = VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT | VK_MEMORY_PROPERTY_HOST_COHERENT_BIT;
  uint32_t type = memory.memoryTypeCount;
  for (uint32_t t = 0; t < memory.memoryTypeCount && type == memory.memoryTypeCount; ++t)
    if ((requirements.memoryTypeBits & (1u << t)) && (memory.memoryTypes[t].propertyFlags & wanted) == wanted) type = t;
  if (type == memory.memoryTypeCount) throw std::runtime_error("view: the presenting device has no host-coherent memory");
  VkMemoryAllocateInfo alloc{};
  alloc.sType = VK_STRUCTURE_TYPE_MEMORY_ALLOCATE_INFO;
  alloc.allocationSize = requirements.size;
  alloc.memoryTypeIndex = type;
  check(vkAllocateMemory(device_, &alloc, nullptr, &b.memory), "vkAllocateMemory");
  check(vkBindBufferMemory(device_, b.buffer, b.memory, 0), "vkBindBufferMemory");
  void* mapped = nullptr;
  check(vkMapMemory(device_, b.memory, 0, VK_WHOLE_SIZE, 0, &mapped), "vkMapMemory");
  b.data = static_cast<uint8_t*>(mapped);
  return b;
}

void Presenter::destroyHostBuffer(HostBuffer& b) {
  vkDestroyBuffer(device_, b.buffer, nullptr);
  vkFreeMemory(device_, b.memory, nullptr);
  b = HostBuffer{};
}

void Presenter::createSwapchain() {
  VkSurfaceCapabilitiesKHR caps;
  check(vkGetPhysicalDeviceSurfaceCapabilitiesKHR(physical_, surface_, &caps), "vkGetPhysicalDeviceSurfaceCapabilitiesKHR");
  VkImageUsageFlags usage = VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT | VK_IMAGE_USAGE_TRANSFER_DST_BIT;
  if ((caps.supportedUsageFlags & usage) != usage)
    throw std::runtime_error("view: the surface's images cannot be copied to (no transfer-destination usage)");
  // Reading frames back (screenshots) needs more than presenting does: asked for where offered.
  readable_ = caps.supportedUsageFlags & VK_IMAGE_USAGE_TRANSFER_SRC_BIT;
  if (readable_) usage |= VK_IMAGE_USAGE_TRANSFER_SRC_BIT;
  int fbWidth = 0, fbHeight = 0;
  glfwGetFramebufferSize(window_, &fbWidth, &fbHeight);
  extent_ = caps.currentExtent.width != UINT32_MAX
                ? caps.currentExtent
                : VkExtent2D{std::clamp(uint32_t(fbWidth), caps.minImageExtent.width, caps.maxImageExtent.width),
                             std::clamp(uint32_t(fbHeight), caps.minImageExtent.height, caps.maxImageExtent.height)};
  if (extent_.width == 0 || extent_.height == 0) return;  // minimized
  minImageCount_ = caps.maxImageCount ? std::min(caps.minImageCount + 1, caps.maxImageCount) : caps.minImageCount + 1;

  VkSwapchainCreateInfoKHR info{};

  info.sType = VK_STRUCTURE_TYPE_SWAPCHAIN_CREATE_INFO_KHR;
  info.surface = surface_;
  info.minImageCount = minImageCount_;
  info.imageFormat = format_.format;
  info.imageColorSpace = format_.colorSpace;
  info.imageExtent = extent_;
  info.imageArrayLayers = 1;
  info.imageUsage = usage;
  info.imageSharingMode = VK_SHARING_MODE_EXCLUSIVE;
  info.preTransform = caps.currentTransform;
  info.compositeAlpha = VK_COMPOSITE_ALPHA_OPAQUE_BIT_KHR;
  info.presentMode = VK_PRESENT_MODE_FIFO_KHR;  // the one mode every surface has
  info.clipped = VK_TRUE;
  check(vkCreateSwapchainKHR(device_, &info, nullptr, &swapchain_), "vkCreateSwapchainKHR");
  uint32_t count = 0;
  vkGetSwapchainImagesKHR(device_, swapchain_, &count, nullptr);
  images_.resize(count);
  vkGetSwapchainImagesKHR(device_, swapchain_, &count, images_.data());
  for (VkImage image : images_) {
    VkImageViewCreateInfo viewInfo{};
    viewInfo.sType = VK_STRUCTURE_TYPE_IMAGE_VIEW_CREATE_INFO;
    viewInfo.image = image;
    viewInfo.viewType = VK_IMAGE_VIEW_TYPE_2D;
    viewInfo.format = format_.format;
    viewInfo.subresourceRange = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 1, 0, 1};
    VkImageView view;
    check(vkCreateImageView(device_, &viewInfo, nullptr, &view), "vkCreateImageView");
    views_.push_back(view);
    VkFramebufferCreateInfo fbInfo{};
    fbInfo.sType = VK_STRUCTURE_TYPE_FRAMEBUFFER_CREATE_INFO;
    fbInfo.renderPass = renderPass_;
    fbInfo.attachmentCount = 1;
    fbInfo.pAttachments = &view;
    fbInfo.width = extent_.width;
    fbInfo.height = extent_.height;
    fbInfo.layers = 1;
    VkFramebuffer framebuffer;
    check(vkCreateFramebuffer(device_, &fbInfo, nullptr, &framebuffer), "vkCreateFramebuffer");
    framebuffers_.push_back(framebuffer);
    VkSemaphoreCreateInfo semaphoreInfo{};
    semaphoreInfo.sType = VK_STRUCTURE_TYPE_SEMAPHORE_CREATE_INFO;
    VkSemaphore semaphore;
    check(vkCreateSemaphore(device_, &semaphoreInfo, nullptr, &semaphore), "vkCreateSemaphore");
    renderFinished_.push_back(semaphore);
  }
  const VkDeviceSize bytes = VkDeviceSize(extent_.width) * extent_.height * 4;
  upload_ = createHostBuffer(bytes, VK_BUFFER_USAGE_TRANSFER_SRC_BIT);
  readback_ = createHostBuffer(bytes, VK_BUFFER_USAGE_TRANSFER_DST_BIT);
}

void Presenter::destroySwapchain() {
  if (!swapchain_) return;
  for (VkFramebuffer framebuffer : framebuffers_) vkDestroyFramebuffer(device_, framebuffer, nullptr);
  for (VkImageView view : views_) vkDestroyImageView(device_, view, nullptr);
  for (VkSemaphore semaphore : renderFinished_) vkDestroySemaphore(device_, semaphore, nullptr);
  framebuffers_.clear();
  views_.clear();
  renderFinished_.clear();
  images_.clear();
  destroyHostBuffer(upload_);
  destroyHostBuffer(readback_);
  vkDestroySwapchainKHR(device_, swapchain_, nullptr);
  swapchain_ = VK_NULL_HANDLE;
}

void Presenter::upload(VkCommandBuffer cmd, VkImage target, const Image& image) {
  const uint32_t w = extent_.width, h = extent_.height;
  const bool bgra = isBgra(format_.format);
  std::memset(upload_.data, 0, size_t(w) * h * 4);
  const uint32_t cw = std::min(w, image.width), ch = std::min(h, image.height);
  for (uint32_t y = 0; y < ch; ++y)
    for (uint32_t x = 0; x < cw; ++x) {
      const uint8_t* rgb = &image.pixels[(size_t(y) * image.width + x) * 3];
      uint8_t* texel = &upload_.data[(size_t(y) * w + x) * 4];
      texel[0] = bgra ? rgb[2] : rgb[0];
      texel[1] = rgb[1];
      texel[2] = bgra ? rgb[0] : rgb[2];
      texel[3] = 255;
    }
  VkBufferImageCopy region{};
  region.imageSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1};
  region.imageExtent = {w, h, 1};
  vkCmdCopyBufferToImage(cmd, upload_.buffer, target, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, 1, &region);
  ++counts_.hostUploads;
}

void Presenter::blit(VkCommandBuffer cmd, VkImage target, const gpu::ShadedImage& source) {
  const uint32_t w = std::min(extent_.width, source.width), h = std::min(extent_.height, source.height);
  if (w != extent_.width || h != extent_.height) {
    // The window grew since the frame was sized: what the image does not cover is black.
    const VkClearColorValue black{};
    const VkImageSubresourceRange range{VK_IMAGE_ASPECT_COLOR_BIT, 0, 1, 0, 1};
    vkCmdClearColorImage(cmd, target, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, &black, 1, &range);
    imageBarrier(cmd, target, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL,
                 VK_PIPELINE_STAGE_TRANSFER_BIT, VK_ACCESS_TRANSFER_WRITE_BIT, VK_PIPELINE_STAGE_TRANSFER_BIT,
                 VK_ACCESS_TRANSFER_WRITE_BIT);
  }
  // A blit, not a copy: it converts sombra's RGBA into the swapchain's byte order, texel for texel.
  VkImageBlit region{};
  region.srcSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1};
  region.srcOffsets[1] = {int32_t(w), int32_t(h), 1};
  region.dstSubresource = region.srcSubresource;
  region.dstOffsets[1] = region.srcOffsets[1];
  vkCmdBlitImage(cmd, source.image, source.layout, target, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, 1, &region,
                 VK_FILTER_NEAREST);
  ++counts_.deviceFrames;
}

void Presenter::recordFrame(VkCommandBuffer cmd, uint32_t imageIndex, const Source& source, ImDrawData* drawData,
                            bool capture) {
  VkCommandBufferBeginInfo begin{};
  begin.sType = VK_STRUCTURE_TYPE_COMMAND_BUFFER_BEGIN_INFO;
  begin.flags = VK_COMMAND_BUFFER_USAGE_ONE_TIME_SUBMIT_BIT;
  check(vkBeginCommandBuffer(cmd, &begin), "vkBeginCommandBuffer");
  vkCmdResetQueryPool(cmd, timestamps_, 0, 2);
  vkCmdWriteTimestamp(cmd, VK_PIPELINE_STAGE_TOP_OF_PIPE_BIT, timestamps_, 0);
  // sombra's commands first: they do not wait for the swapchain image, only the blit does.
  const std::optional<gpu::ShadedImage> shaded =
      source.frame ? std::optional<gpu::ShadedImage>((*source.frame)(cmd)) : std::nullopt;
  const VkImage target = images_[imageIndex];
  imageBarrier(cmd, target, VK_IMAGE_LAYOUT_UNDEFINED, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL,
               VK_PIPELINE_STAGE_TRANSFER_BIT, 0, VK_PIPELINE_STAGE_TRANSFER_BIT, VK_ACCESS_TRANSFER_WRITE_BIT);
  if (shaded)
    blit(cmd, target, *shaded);
  else
    upload(cmd, target, *source.image);
  imageBarrier(cmd, target, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL,
               VK_PIPELINE_STAGE_TRANSFER_BIT, VK_ACCESS_TRANSFER_WRITE_BIT, VK_PIPELINE_STAGE_COLOR_ATTACHMENT_OUTPUT_BIT,
               VK_ACCESS_COLOR_ATTACHMENT_READ_BIT | VK_ACCESS_COLOR_ATTACHMENT_WRITE_BIT);
  VkRenderPassBeginInfo pass{};
  pass.sType = VK_STRUCTURE_TYPE_RENDER_PASS_BEGIN_INFO;
  pass.renderPass = renderPass_;
  pass.framebuffer = framebuffers_[imageIndex];
  pass.renderArea = {{0, 0}, extent_};
  vkCmdBeginRenderPass(cmd, &pass, VK_SUBPASS_CONTENTS_INLINE);
  if (drawData) ImGui_ImplVulkan_RenderDrawData(drawData, cmd);
  vkCmdEndRenderPass(cmd);
  VkImageLayout layout = VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL;
  VkPipelineStageFlags stage = VK_PIPELINE_STAGE_COLOR_ATTACHMENT_OUTPUT_BIT;
  VkAccessFlags access = VK_ACCESS_COLOR_ATTACHMENT_WRITE_BIT;
  if (capture) {
    imageBarrier(cmd, target, layout, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, stage, access, VK_PIPELINE_STAGE_TRANSFER_BIT,
                 VK_ACCESS_TRANSFER_READ_BIT);
    VkBufferImageCopy region{};
    region.imageSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1};
    region.imageExtent = {extent_.width, extent_.height, 1};
    vkCmdCopyImageToBuffer(cmd, target, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, readback_.buffer, 1, &region);
    layout = VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL;
    stage = VK_PIPELINE_STAGE_TRANSFER_BIT;
    access = 0;
  }
  imageBarrier(cmd, target, layout, VK_IMAGE_LAYOUT_PRESENT_SRC_KHR, stage, access, VK_PIPELINE_STAGE_BOTTOM_OF_PIPE_BIT, 0);
  vkCmdWriteTimestamp(cmd, VK_PIPELINE_STAGE_BOTTOM_OF_PIPE_BIT, timestamps_, 1);
  check(vkEndCommandBuffer(cmd), "vkEndCommandBuffer");
}

std::optional<Image> Presenter::present(const Image& image, ImDrawData* drawData, bool capture) {
  return present(Source{&image, nullptr}, drawData, capture);
}

std::optional<Image> Presenter::present(const DeviceFrame& frame, ImDrawData* drawData, bool capture) {
  return present(Source{nullptr, &frame}, drawData, capture);
}

std::optional<Image> Presenter::present(const Source& source, ImDrawData* drawData, bool capture) {
  if (capture && !readable_)
    throw std::runtime_error("view: this surface's images cannot be read back, so no screenshot can be taken");
  int fbWidth = 0, fbHeight = 0;
  glfwGetFramebufferSize(window_, &fbWidth, &fbHeight);
  if (!swapchain_ || uint32_t(fbWidth) != extent_.width || uint32_t(fbHeight) != extent_.height) {
    vkDeviceWaitIdle(device_);
    destroySwapchain();
    createSwapchain();
    ImGui_ImplVulkan_SetMinImageCount(std::max(minImageCount_, 2u));
  }
  if (!swapchain_) return std::nullopt;

  uint32_t imageIndex = 0;
  VkResult acquired = vkAcquireNextImageKHR(device_, swapchain_, UINT64_MAX, imageAcquired_, VK_NULL_HANDLE, &imageIndex);
  if (acquired == VK_ERROR_OUT_OF_DATE_KHR) {
    // The next call remakes the swapchain at the window's new size.
    destroySwapchain();
    return std::nullopt;
  }
  if (acquired != VK_SUBOPTIMAL_KHR) check(acquired, "vkAcquireNextImageKHR");

  recordFrame(commandBuffer_, imageIndex, source, drawData, capture);
  const VkPipelineStageFlags waitStage = VK_PIPELINE_STAGE_TRANSFER_BIT;
  VkSubmitInfo submit{};
  submit.sType = VK_STRUCTURE_TYPE_SUBMIT_INFO;
  submit.waitSemaphoreCount = 1;
  submit.pWaitSemaphores = &imageAcquired_;
  submit.pWaitDstStageMask = &waitStage;
  submit.commandBufferCount = 1;
  submit.pCommandBuffers = &commandBuffer_;
  submit.signalSemaphoreCount = 1;
  submit.pSignalSemaphores = &renderFinished_[imageIndex];
  check(vkQueueSubmit(queue_, 1, &submit, frameFence_), "vkQueueSubmit");
  VkPresentInfoKHR presentInfo{};
  presentInfo.sType = VK_STRUCTURE_TYPE_PRESENT_INFO_KHR;
  presentInfo.waitSemaphoreCount = 1;
  presentInfo.pWaitSemaphores = &renderFinished_[imageIndex];
  presentInfo.swapchainCount = 1;
  presentInfo.pSwapchains = &swapchain_;
  presentInfo.pImageIndices = &imageIndex;
  const VkResult presented = vkQueuePresentKHR(queue_, &presentInfo);
  // One frame in flight (within Session::record's contract): the CPU decides the next frame's
  // camera and light while nothing else is left to overlap with on one queue.
  check(vkWaitForFences(device_, 1, &frameFence_, VK_TRUE, UINT64_MAX), "vkWaitForFences");
  check(vkResetFences(device_, 1, &frameFence_), "vkResetFences");
  uint64_t ticks[2] = {0, 0};
  check(vkGetQueryPoolResults(device_, timestamps_, 0, 2, sizeof(ticks), ticks, sizeof(uint64_t),
                              VK_QUERY_RESULT_64_BIT | VK_QUERY_RESULT_WAIT_BIT),
        "vkGetQueryPoolResults");
  frameGpuMs_ = double(ticks[1] - ticks[0]) * timestampPeriod_ * 1e-6;
  if (presented != VK_SUBOPTIMAL_KHR && presented != VK_ERROR_OUT_OF_DATE_KHR) check(presented, "vkQueuePresentKHR");

  if (!capture) return Image();
  Image shot(extent_.width, extent_.height, 3);
  const bool bgra = isBgra(format_.format);
  for (size_t i = 0; i < size_t(extent_.width) * extent_.height; ++i) {
    const uint8_t* texel = &readback_.data[i * 4];
    shot.pixels[i * 3 + 0] = bgra ? texel[2] : texel[0];
    shot.pixels[i * 3 + 1] = texel[1];
    shot.pixels[i * 3 + 2] = bgra ? texel[0] : texel[2];
  }
  return shot;
}

}  // namespace sombra::cli::view
