// host_frame SCENE METHOD TIME OUT_MASK.png [WIDTH HEIGHT]: a host renderer with sombra inside.
// It makes its own Vulkan device, rasterizes SCENE into its own depth image, has sombra record
// METHOD's shadow mask into the same command buffer (Session::record), shades with that mask in
// its own compute pass, and writes the mask (white = lit) to OUT_MASK.png. It equals
// `sombra render SCENE --method METHOD --out D`'s D/mask.png wherever the method decides every
// pixel (it prints the pixels left in doubt, which only render() has the exact referee decide).
// TIME is the scene's time in seconds (sombra/scene/animation.hpp): the session is opened on the
// scene at rest and moved to TIME with Session::updatePositions, as a host moves its geometry;
// TIME must be 0 for a scene without motion.
#include <algorithm>
#include <cstdio>
#include <cstring>
#include <exception>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include <glm/gtc/matrix_transform.hpp>
#include <vulkan/vulkan_raii.hpp>

#include "sombra/gpu/device_request.hpp"
#include "sombra/gpu/renderer.hpp"
#include "sombra/image/image.hpp"
#include "sombra/scene/animation.hpp"
#include "sombra/scene/load.hpp"

namespace {

const uint32_t kDepthVert[] =
#include "depth.vert.inc"
    ;
const uint32_t kShadeComp[] =
#include "shade.comp.inc"
    ;

// The host's device: a GPU if there is one, else the first device (as sombra picks), with the
// features sombra asks for (DeviceRequest).
struct Device {
  vk::raii::Context context;
  vk::raii::Instance instance{nullptr};
  vk::raii::PhysicalDevice physical{nullptr};
  vk::raii::Device device{nullptr};
  uint32_t family = 0;
  std::optional<sombra::gpu::DeviceRequest> request;

  Device() {
    const vk::ApplicationInfo app("host_frame", 1, "host_frame", 1, VK_API_VERSION_1_3);
    instance = vk::raii::Instance(context, vk::InstanceCreateInfo({}, &app));
    vk::raii::PhysicalDevices devices(instance);
    const auto gpu = std::find_if(devices.begin(), devices.end(), [](const vk::raii::PhysicalDevice& d) {
      const auto type = d.getProperties().deviceType;
      return type == vk::PhysicalDeviceType::eDiscreteGpu || type == vk::PhysicalDeviceType::eIntegratedGpu;
    });
    physical = std::move(gpu != devices.end() ? *gpu : devices.front());
    const auto families = physical.getQueueFamilyProperties();
    const auto wanted = vk::QueueFlagBits::eGraphics | vk::QueueFlagBits::eCompute;
    while (family < families.size() &&
           ((families[family].queueFlags & wanted) != wanted || families[family].timestampValidBits == 0))
      ++family;
    if (family == families.size()) throw std::runtime_error("no graphics and compute queue with timestamps");

    request.emplace(*physical);
    const std::vector<const char*> names = request->extensionNames();
    const float priority = 1.0f;
    const vk::DeviceQueueCreateInfo queue({}, family, 1, &priority);
    vk::DeviceCreateInfo info({}, queue, {}, names);
    info.pNext = request->features();
    device = vk::raii::Device(physical, info);
  }

  sombra::gpu::ExternalDevice external() const {
    sombra::gpu::ExternalDevice e;
    e.instance = *instance;
    e.physicalDevice = *physical;
    e.device = *device;
    e.queueFamily = family;
    e.enabledFeatures = request->features();
    e.enabledExtensions = request->extensions();
    return e;
  }

  vk::raii::DeviceMemory bind(const vk::MemoryRequirements& needs, vk::MemoryPropertyFlags wanted) const {
    const auto properties = physical.getMemoryProperties();
    for (uint32_t i = 0; i < properties.memoryTypeCount; ++i)
      if ((needs.memoryTypeBits & (1u << i)) && (properties.memoryTypes[i].propertyFlags & wanted) == wanted)
        return vk::raii::DeviceMemory(device, vk::MemoryAllocateInfo(needs.size, i));
    throw std::runtime_error("no memory type for a host_frame resource");
  }
};

struct Image {
  vk::raii::Image image{nullptr};
  vk::raii::DeviceMemory memory{nullptr};
  vk::raii::ImageView view{nullptr};

  Image(const Device& d, uint32_t width, uint32_t height, vk::Format format, vk::ImageUsageFlags usage,
        vk::ImageAspectFlags aspect) {
    image = vk::raii::Image(d.device, vk::ImageCreateInfo({}, vk::ImageType::e2D, format, {width, height, 1}, 1, 1,
                                                          vk::SampleCountFlagBits::e1, vk::ImageTiling::eOptimal, usage));
    memory = d.bind(image.getMemoryRequirements(), vk::MemoryPropertyFlagBits::eDeviceLocal);
    image.bindMemory(*memory, 0);
    view = vk::raii::ImageView(d.device, vk::ImageViewCreateInfo({}, *image, vk::ImageViewType::e2D, format, {},
                                                                 vk::ImageSubresourceRange(aspect, 0, 1, 0, 1)));
  }
};

struct Buffer {
  vk::raii::Buffer buffer{nullptr};
  vk::raii::DeviceMemory memory{nullptr};
  void* mapped = nullptr;

  Buffer(const Device& d, vk::DeviceSize size, vk::BufferUsageFlags usage) {
    buffer = vk::raii::Buffer(d.device, vk::BufferCreateInfo({}, size, usage));
    memory = d.bind(buffer.getMemoryRequirements(),
                    vk::MemoryPropertyFlagBits::eHostVisible | vk::MemoryPropertyFlagBits::eHostCoherent);
    buffer.bindMemory(*memory, 0);
    mapped = memory.mapMemory(0, size);
  }
};

void imageBarrier(vk::CommandBuffer cmd, vk::Image image, vk::ImageAspectFlags aspect, vk::ImageLayout from,
                  vk::ImageLayout to, vk::PipelineStageFlags2 srcStage, vk::AccessFlags2 srcAccess,
                  vk::PipelineStageFlags2 dstStage, vk::AccessFlags2 dstAccess) {
  const vk::ImageMemoryBarrier2 barrier(srcStage, srcAccess, dstStage, dstAccess, from, to, VK_QUEUE_FAMILY_IGNORED,
                                        VK_QUEUE_FAMILY_IGNORED, image, vk::ImageSubresourceRange(aspect, 0, 1, 0, 1));
  cmd.pipelineBarrier2(vk::DependencyInfo({}, {}, {}, barrier));
}

// The host's view-projection of the scene's camera (Vulkan clip space, y down, depth 0 near .. 1
// far), the far plane beyond the scene's farthest corner. Only the host's depth uses it: sombra
// rasterizes its own G-buffer of the same camera.
glm::mat4 viewProjection(const sombra::Scene& scene, uint32_t width, uint32_t height) {
  glm::vec3 lo(1e30f), hi(-1e30f);
  for (const glm::vec3& p : scene.positions) lo = glm::min(lo, p), hi = glm::max(hi, p);
  const sombra::Camera& c = scene.camera;
  const float far = 1.01f * (glm::distance(c.position, 0.5f * (lo + hi)) + 0.5f * glm::distance(lo, hi)) + 1e-3f;
  glm::mat4 projection =
      glm::perspectiveRH_ZO(glm::radians(c.fovYDegrees), float(width) / float(height), far * 1e-4f, far);
  projection[1][1] = -projection[1][1];
  return projection * glm::lookAtRH(c.position, c.position + c.direction, c.up);
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 5 && argc != 7) {
    std::fprintf(stderr, "usage: %s SCENE METHOD TIME OUT_MASK.png [WIDTH HEIGHT]\n", argv[0]);
    return 2;
  }
  try {
    const std::string method = argv[2];
    const double time = std::stod(argv[3]);
    const uint32_t width = argc == 7 ? uint32_t(std::stoul(argv[5])) : 320;
    const uint32_t height = argc == 7 ? uint32_t(std::stoul(argv[6])) : 240;
    sombra::Scene scene = sombra::loadScene(argv[1]);
    Device d;
    sombra::gpu::Renderer renderer(d.external());
    sombra::gpu::MethodOptions options;
    options.method = sombra::gpu::parseMethod(method);
    sombra::gpu::Session session = renderer.open(scene, width, height, options);
    if (time != 0.0) {
      const std::optional<sombra::SceneAnimation> animation = sombra::SceneAnimation::of(scene);
      if (!animation)
        throw std::invalid_argument(std::string("TIME ") + argv[3] + ": scene " + argv[1] +
                                    " has no motion (spheres:NxM:orbit, hairball:N:wave move), so TIME must be 0");
      scene.positions = animation->positionsAt(time);
      session.updatePositions(scene.positions);
    }
    const sombra::gpu::MaskImage mask = session.mask();

    // The host's resources: scene geometry, depth, shaded image, mask read-back.
    using Usage = vk::BufferUsageFlagBits;
    Buffer vertices(d, scene.positions.size() * sizeof(glm::vec3), Usage::eVertexBuffer);
    std::memcpy(vertices.mapped, scene.positions.data(), scene.positions.size() * sizeof(glm::vec3));
    Buffer indices(d, scene.triangles.size() * sizeof(glm::uvec3), Usage::eIndexBuffer);
    std::memcpy(indices.mapped, scene.triangles.data(), scene.triangles.size() * sizeof(glm::uvec3));
    const Image depth(d, width, height, vk::Format::eD32Sfloat,
                      vk::ImageUsageFlagBits::eDepthStencilAttachment | vk::ImageUsageFlagBits::eSampled,
                      vk::ImageAspectFlagBits::eDepth);
    const Image shaded(d, width, height, vk::Format::eR8G8B8A8Unorm,
                       vk::ImageUsageFlagBits::eStorage | vk::ImageUsageFlagBits::eTransferSrc,
                       vk::ImageAspectFlagBits::eColor);
    const size_t pixels = size_t(width) * height;
    Buffer maskBytes(d, pixels, Usage::eTransferDst);
    Buffer shadedBytes(d, pixels * 4, Usage::eTransferDst);

    // The depth pass: vertex stage only.
    const vk::raii::ShaderModule depthVert(d.device, vk::ShaderModuleCreateInfo({}, sizeof(kDepthVert), kDepthVert));
    const vk::PushConstantRange push(vk::ShaderStageFlagBits::eVertex, 0, sizeof(glm::mat4));
    const vk::raii::PipelineLayout depthLayout(d.device, vk::PipelineLayoutCreateInfo({}, {}, push));
    const vk::PipelineShaderStageCreateInfo depthStage({}, vk::ShaderStageFlagBits::eVertex, *depthVert, "main");
    const vk::VertexInputBindingDescription binding(0, sizeof(glm::vec3));
    const vk::VertexInputAttributeDescription attribute(0, 0, vk::Format::eR32G32B32Sfloat, 0);
    const vk::PipelineVertexInputStateCreateInfo vertexInput({}, binding, attribute);
    const vk::PipelineInputAssemblyStateCreateInfo assembly({}, vk::PrimitiveTopology::eTriangleList);
    const vk::Viewport viewport(0.0f, 0.0f, float(width), float(height), 0.0f, 1.0f);
    const vk::Rect2D area({0, 0}, {width, height});
    const vk::PipelineViewportStateCreateInfo viewportState({}, viewport, area);
    vk::PipelineRasterizationStateCreateInfo raster;
    raster.setLineWidth(1.0f);  // no culling: triangle soups have either winding
    const vk::PipelineMultisampleStateCreateInfo multisample;
    const vk::PipelineDepthStencilStateCreateInfo depthTest({}, true, true, vk::CompareOp::eLess);
    const vk::PipelineColorBlendStateCreateInfo blend;
    vk::PipelineRenderingCreateInfo rendering({}, {}, vk::Format::eD32Sfloat);
    vk::GraphicsPipelineCreateInfo depthInfo({}, depthStage, &vertexInput, &assembly, nullptr, &viewportState, &raster,
                                             &multisample, &depthTest, &blend, nullptr, *depthLayout);
    depthInfo.pNext = &rendering;
    const vk::raii::Pipeline depthPipeline(d.device, nullptr, depthInfo);

    // The shading pass: the host's depth (sampled), sombra's mask (storage image), the shaded image.
    const vk::raii::ShaderModule shadeComp(d.device, vk::ShaderModuleCreateInfo({}, sizeof(kShadeComp), kShadeComp));
    const std::array bindings = {
        vk::DescriptorSetLayoutBinding(0, vk::DescriptorType::eCombinedImageSampler, 1, vk::ShaderStageFlagBits::eCompute),
        vk::DescriptorSetLayoutBinding(1, vk::DescriptorType::eStorageImage, 1, vk::ShaderStageFlagBits::eCompute),
        vk::DescriptorSetLayoutBinding(2, vk::DescriptorType::eStorageImage, 1, vk::ShaderStageFlagBits::eCompute)};
    const vk::raii::DescriptorSetLayout setLayout(d.device, vk::DescriptorSetLayoutCreateInfo({}, bindings));
    const vk::raii::PipelineLayout shadeLayout(d.device, vk::PipelineLayoutCreateInfo({}, *setLayout));
    const vk::raii::Pipeline shadePipeline(
        d.device, nullptr,
        vk::ComputePipelineCreateInfo({}, vk::PipelineShaderStageCreateInfo({}, vk::ShaderStageFlagBits::eCompute,
                                                                           *shadeComp, "main"),
                                      *shadeLayout));
    const std::array poolSizes = {vk::DescriptorPoolSize(vk::DescriptorType::eCombinedImageSampler, 1),
                                  vk::DescriptorPoolSize(vk::DescriptorType::eStorageImage, 2)};
    const vk::raii::DescriptorPool descriptorPool(
        d.device, vk::DescriptorPoolCreateInfo(vk::DescriptorPoolCreateFlagBits::eFreeDescriptorSet, 1, poolSizes));
    vk::raii::DescriptorSets sets(d.device, vk::DescriptorSetAllocateInfo(*descriptorPool, *setLayout));
    const vk::raii::Sampler sampler(d.device, vk::SamplerCreateInfo());
    const vk::DescriptorImageInfo depthInfoImage(*sampler, *depth.view, vk::ImageLayout::eShaderReadOnlyOptimal);
    const vk::DescriptorImageInfo maskInfo({}, mask.view, vk::ImageLayout(mask.layout));
    const vk::DescriptorImageInfo shadedInfo({}, *shaded.view, vk::ImageLayout::eGeneral);
    d.device.updateDescriptorSets(
        {vk::WriteDescriptorSet(*sets[0], 0, 0, vk::DescriptorType::eCombinedImageSampler, depthInfoImage),
         vk::WriteDescriptorSet(*sets[0], 1, 0, vk::DescriptorType::eStorageImage, maskInfo),
         vk::WriteDescriptorSet(*sets[0], 2, 0, vk::DescriptorType::eStorageImage, shadedInfo)},
        {});

    // One frame: the host's depth pass, sombra's shadow work, the host's shading, the read-backs.
    const vk::raii::CommandPool pool(d.device, vk::CommandPoolCreateInfo({}, d.family));
    vk::raii::CommandBuffers commands(d.device, vk::CommandBufferAllocateInfo(*pool, vk::CommandBufferLevel::ePrimary, 1));
    const vk::CommandBuffer cmd = *commands[0];
    using Stage = vk::PipelineStageFlagBits2;
    using Access = vk::AccessFlagBits2;
    const auto depthAspect = vk::ImageAspectFlagBits::eDepth;
    const auto color = vk::ImageAspectFlagBits::eColor;
    cmd.begin(vk::CommandBufferBeginInfo(vk::CommandBufferUsageFlagBits::eOneTimeSubmit));
    imageBarrier(cmd, *depth.image, depthAspect, vk::ImageLayout::eUndefined, vk::ImageLayout::eDepthAttachmentOptimal,
                 Stage::eNone, {}, Stage::eEarlyFragmentTests | Stage::eLateFragmentTests,
                 Access::eDepthStencilAttachmentRead | Access::eDepthStencilAttachmentWrite);
    const vk::RenderingAttachmentInfo depthAttachment(*depth.view, vk::ImageLayout::eDepthAttachmentOptimal, {}, {}, {},
                                                      vk::AttachmentLoadOp::eClear, vk::AttachmentStoreOp::eStore,
                                                      vk::ClearValue(vk::ClearDepthStencilValue(1.0f, 0)));
    cmd.beginRendering(vk::RenderingInfo({}, area, 1, 0, {}, &depthAttachment));
    cmd.bindPipeline(vk::PipelineBindPoint::eGraphics, *depthPipeline);
    cmd.pushConstants<glm::mat4>(*depthLayout, vk::ShaderStageFlagBits::eVertex, 0, viewProjection(scene, width, height));
    cmd.bindVertexBuffers(0, *vertices.buffer, vk::DeviceSize(0));
    cmd.bindIndexBuffer(*indices.buffer, 0, vk::IndexType::eUint32);
    cmd.drawIndexed(uint32_t(3 * scene.triangles.size()), 1, 0, 0, 0);
    cmd.endRendering();
    imageBarrier(cmd, *depth.image, depthAspect, vk::ImageLayout::eDepthAttachmentOptimal,
                 vk::ImageLayout::eShaderReadOnlyOptimal, Stage::eLateFragmentTests,
                 Access::eDepthStencilAttachmentWrite, Stage::eComputeShader, Access::eShaderSampledRead);

    // sombra's part: on exit its mask is written and visible to compute shaders' storage reads
    // (RecordTargets' defaults), in GENERAL: the shading pass reads it with no barrier of its own.
    session.record(cmd, sombra::gpu::FrameView{scene.camera, {scene.light}});

    imageBarrier(cmd, *shaded.image, color, vk::ImageLayout::eUndefined, vk::ImageLayout::eGeneral, Stage::eNone, {},
                 Stage::eComputeShader, Access::eShaderStorageWrite);
    cmd.bindPipeline(vk::PipelineBindPoint::eCompute, *shadePipeline);
    cmd.bindDescriptorSets(vk::PipelineBindPoint::eCompute, *shadeLayout, 0, *sets[0], {});
    cmd.dispatch((width + 7) / 8, (height + 7) / 8, 1);
    // The copies of mask and shaded image follow the shading (which read the one, wrote the other).
    const vk::MemoryBarrier2 toCopy(Stage::eComputeShader, Access::eShaderStorageWrite, Stage::eCopy,
                                    Access::eTransferRead);
    cmd.pipelineBarrier2(vk::DependencyInfo({}, toCopy));
    const vk::BufferImageCopy region(0, 0, 0, vk::ImageSubresourceLayers(color, 0, 0, 1), {0, 0, 0}, {width, height, 1});
    cmd.copyImageToBuffer(mask.image, vk::ImageLayout(mask.layout), *maskBytes.buffer, region);
    cmd.copyImageToBuffer(*shaded.image, vk::ImageLayout::eGeneral, *shadedBytes.buffer, region);
    const vk::MemoryBarrier2 toHost(Stage::eCopy, Access::eTransferWrite, Stage::eHost, Access::eHostRead);
    cmd.pipelineBarrier2(vk::DependencyInfo({}, toHost));
    cmd.end();
    const vk::raii::Fence fence(d.device, vk::FenceCreateInfo());
    const vk::raii::Queue queue(d.device, d.family, 0);
    queue.submit(vk::SubmitInfo({}, {}, cmd), *fence);
    if (d.device.waitForFences(*fence, true, UINT64_MAX) != vk::Result::eSuccess)
      throw std::runtime_error("waiting for the frame failed");

    // The mask (1 lit, 0 shadow; a pixel in doubt is written lit and counted) and what the
    // shading pass made of it.
    const auto* bytes = static_cast<const uint8_t*>(maskBytes.mapped);
    const auto* rgba = static_cast<const uint8_t*>(shadedBytes.mapped);
    std::vector<uint8_t> lit(pixels);
    size_t doubted = 0, shadowed = 0, darkShaded = 0;
    for (size_t i = 0; i < pixels; ++i) {
      lit[i] = bytes[i] >= 64 ? 1 : 0;
      doubted += bytes[i] >= 64 && bytes[i] <= 191;
      shadowed += 1 - lit[i];
      darkShaded += rgba[4 * i] == uint8_t(0.8f * 0.25f * 255.0f + 0.5f);
    }
    sombra::writePng(argv[4], sombra::maskImage(width, height, lit));
    std::printf("%s on %s: %zu shadowed pixels of %zu, %zu in doubt; %zu shaded in shadow by the host's pass\n",
                method.c_str(), renderer.deviceName().c_str(), shadowed, pixels, doubted, darkShaded);
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "host_frame: %s\n", e.what());
    return 1;
  }
}
