// Session::record() into a command buffer the host owns, on the host's device under
// synchronization validation: the mask the host reads back after the recorded commands is
// render()'s, pixel for pixel, with frames in flight as the contract allows, and so is the shaded
// image with RecordTargets::shade; nothing is reported; and without the recording's last barrier
// the host's read of the mask is a hazard.
#include <cstring>
#include <string>
#include <utility>
#include <vector>

#include <gtest/gtest.h>
#include <vulkan/vulkan_raii.hpp>

#include "gpu_test_renderer.hpp"
#include "host_device.hpp"
#include "renderer_hooks.hpp"
#include "sombra/scene/load.hpp"
#include "sombra/util/error.hpp"

namespace sombra {
namespace {

constexpr uint32_t kWidth = 64;
constexpr uint32_t kHeight = 48;
constexpr vk::DeviceSize kPixels = kWidth * kHeight;

using Stage = vk::PipelineStageFlagBits2;
using Access = vk::AccessFlagBits2;

uint32_t memoryType(const test::HostDevice& host, uint32_t bits, vk::MemoryPropertyFlags wanted) {
  const auto properties = host.physical.getMemoryProperties();
  for (uint32_t i = 0; i < properties.memoryTypeCount; ++i)
    if ((bits & (1u << i)) && (properties.memoryTypes[i].propertyFlags & wanted) == wanted) return i;
  throw std::runtime_error("no memory type");
}

// A host-visible buffer the host's frame copies a mask into.
struct ReadBack {
  vk::raii::Buffer buffer{nullptr};
  vk::raii::DeviceMemory memory{nullptr};
  void* mapped = nullptr;

  ReadBack(const test::HostDevice& host, vk::DeviceSize size) {
    buffer = vk::raii::Buffer(host.device, vk::BufferCreateInfo({}, size, vk::BufferUsageFlagBits::eTransferDst));
    const auto needs = buffer.getMemoryRequirements();
    memory = vk::raii::DeviceMemory(
        host.device,
        vk::MemoryAllocateInfo(needs.size, memoryType(host, needs.memoryTypeBits, vk::MemoryPropertyFlagBits::eHostVisible |
                                                                                       vk::MemoryPropertyFlagBits::eHostCoherent)));
    buffer.bindMemory(*memory, 0);
    mapped = memory.mapMemory(0, size);
  }
};

// The host's own mask image: R8_UNORM, one layer per light.
struct HostMask {
  vk::raii::Image image{nullptr};
  vk::raii::DeviceMemory memory{nullptr};

  HostMask(const test::HostDevice& host, uint32_t layers) {
    image = vk::raii::Image(
        host.device, vk::ImageCreateInfo({}, vk::ImageType::e2D, vk::Format::eR8Unorm, {kWidth, kHeight, 1}, 1, layers,
                                         vk::SampleCountFlagBits::e1, vk::ImageTiling::eOptimal,
                                         vk::ImageUsageFlagBits::eTransferDst | vk::ImageUsageFlagBits::eTransferSrc));
    const auto needs = image.getMemoryRequirements();
    memory = vk::raii::DeviceMemory(
        host.device,
        vk::MemoryAllocateInfo(needs.size, memoryType(host, needs.memoryTypeBits, vk::MemoryPropertyFlagBits::eDeviceLocal)));
    image.bindMemory(*memory, 0);
  }
};

// The host's frames: command buffers and fences of a ring of Session::framesInFlight().
struct HostFrames {
  vk::raii::CommandPool pool{nullptr};
  vk::raii::CommandBuffers commands{nullptr};
  std::vector<vk::raii::Fence> fences;
  vk::Queue queue;

  explicit HostFrames(const test::HostDevice& host) {
    const uint32_t n = gpu::Session::framesInFlight();
    pool = vk::raii::CommandPool(host.device,
                                 vk::CommandPoolCreateInfo(vk::CommandPoolCreateFlagBits::eResetCommandBuffer, host.family));
    commands = vk::raii::CommandBuffers(host.device, vk::CommandBufferAllocateInfo(*pool, vk::CommandBufferLevel::ePrimary, n));
    for (uint32_t i = 0; i < n; ++i) fences.emplace_back(host.device, vk::FenceCreateInfo(vk::FenceCreateFlagBits::eSignaled));
    queue = *vk::raii::Queue(host.device, host.family, 0);
  }

  // Waits for the frame `slot` last held, records `record` into its command buffer and submits it.
  template <typename Record>
  void frame(const test::HostDevice& host, uint32_t slot, Record&& record) {
    ASSERT_EQ(host.device.waitForFences(*fences[slot], true, UINT64_MAX), vk::Result::eSuccess);
    host.device.resetFences(*fences[slot]);
    vk::raii::CommandBuffer& cmd = commands[slot];
    cmd.reset();
    cmd.begin(vk::CommandBufferBeginInfo(vk::CommandBufferUsageFlagBits::eOneTimeSubmit));
    record(*cmd);
    cmd.end();
    const vk::CommandBuffer handle = *cmd;
    queue.submit(vk::SubmitInfo({}, {}, handle), *fences[slot]);
  }

  void finish(const test::HostDevice& host) {
    for (const vk::raii::Fence& fence : fences)
      ASSERT_EQ(host.device.waitForFences(*fence, true, UINT64_MAX), vk::Result::eSuccess);
  }
};

// The host reads the mask with a copy, the first read that targets name.
gpu::RecordTargets copyReads() {
  gpu::RecordTargets targets;
  targets.maskReadStages = VK_PIPELINE_STAGE_2_COPY_BIT;
  targets.maskReadAccess = VK_ACCESS_2_TRANSFER_READ_BIT;
  return targets;
}

// Copies `layers` of a colour image (a mask, or the shaded image) into `to` for the host to read.
void copyToHost(vk::CommandBuffer cmd, vk::Image image, vk::ImageLayout layout, uint32_t layers, const ReadBack& to) {
  const vk::BufferImageCopy region(0, 0, 0, vk::ImageSubresourceLayers(vk::ImageAspectFlagBits::eColor, 0, 0, layers),
                                   {0, 0, 0}, {kWidth, kHeight, 1});
  cmd.copyImageToBuffer(image, layout, *to.buffer, region);
  const vk::MemoryBarrier2 toHost(Stage::eCopy, Access::eTransferWrite, Stage::eHost, Access::eHostRead);
  cmd.pipelineBarrier2(vk::DependencyInfo({}, toHost));
}

// render()'s masks against the bytes the host read: equal where the byte is lit (> 0.75) or shadow
// (< 0.25); the bytes in doubt are as many as the pixels render() had the referee decide.
void expectRenderMasks(const gpu::Rendering& rendered, const uint8_t* bytes) {
  for (size_t light = 0; light < rendered.masks.size(); ++light) {
    SCOPED_TRACE("light " + std::to_string(light));
    uint64_t doubted = 0, differing = 0;
    for (size_t i = 0; i < kPixels; ++i) {
      const uint8_t byte = bytes[light * kPixels + i];
      if (byte > 191 || byte < 64)
        differing += (byte > 191 ? 1 : 0) != rendered.masks[light][i];
      else
        ++doubted;
    }
    EXPECT_EQ(differing, 0u);
    EXPECT_EQ(doubted, rendered.redecidedPixels[light]);
  }
}

gpu::FrameView sceneView(const Scene& scene) { return gpu::FrameView{scene.camera, {scene.light}}; }

TEST(GpuRecord, MaskEqualsRenderWithFramesInFlight) {
  test::HostDevice host(true, true, true);
  const Scene scene = loadScene("default");
  gpu::Renderer renderer(host.external());
  HostFrames frames(host);
  const uint32_t ring = gpu::Session::framesInFlight();
  std::vector<ReadBack> readBacks;
  for (uint32_t i = 0; i < ring; ++i) readBacks.emplace_back(host, kPixels);
  for (const gpu::MethodTraits& method : gpu::methodTraits()) {
    if (!method.onDevice) continue;
    SCOPED_TRACE(method.name);
    gpu::Session session = renderer.open(scene, kWidth, kHeight, test::singleFrame(method.name));
    const gpu::FrameView view = sceneView(scene);
    // Twice round the ring, each frame recorded once the one framesInFlight() before completed;
    // every other frame releases the mask to the default reads (fragment and compute shaders) and
    // the host's copy chains its own barrier after those stages, as the contract has it.
    for (uint32_t frame = 0; frame < 2 * ring; ++frame)
      frames.frame(host, frame % ring, [&](vk::CommandBuffer cmd) {
        if (frame % 2 == 0) {
          session.record(cmd, view, copyReads());
        } else {
          session.record(cmd, view);
          const vk::MemoryBarrier2 chained(Stage::eFragmentShader | Stage::eComputeShader, {}, Stage::eCopy,
                                           Access::eTransferRead);
          cmd.pipelineBarrier2(vk::DependencyInfo({}, chained));
        }
        const gpu::MaskImage mask = session.mask();
        copyToHost(cmd, mask.image, vk::ImageLayout(mask.layout), 1, readBacks[frame % ring]);
      });
    frames.finish(host);
    const gpu::Rendering rendered = session.render(view);
    for (const ReadBack& r : readBacks) expectRenderMasks(rendered, static_cast<const uint8_t*>(r.mapped));
    EXPECT_TRUE(host.validationErrors.empty()) << host.errorText();
    host.validationErrors.clear();
  }
}

TEST(GpuRecord, HostMaskImageHoldsEveryLight) {
  test::HostDevice host(true, true, true);
  const Scene scene = loadScene("default");
  gpu::Renderer renderer(host.external());
  HostFrames frames(host);
  HostMask hostMask(host, 2);
  ReadBack readBack(host, 2 * kPixels);
  const gpu::FrameView view{scene.camera, {scene.light, glm::vec4(-3.0f, 6.0f, 2.0f, 1.0f)}};
  for (const std::string method : {"cssv", "ptsv", "rt"}) {
    SCOPED_TRACE(method);
    gpu::Session session = renderer.open(scene, kWidth, kHeight, test::singleFrame(method));
    frames.frame(host, 0, [&](vk::CommandBuffer cmd) {
      gpu::RecordTargets targets = copyReads();
      targets.mask = *hostMask.image;
      targets.maskFinalLayout = VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL;
      session.record(cmd, view, targets);
      copyToHost(cmd, *hostMask.image, vk::ImageLayout::eTransferSrcOptimal, 2, readBack);
    });
    frames.finish(host);
    const gpu::Rendering rendered = session.render(view);
    ASSERT_EQ(rendered.masks.size(), 2u);
    EXPECT_NE(rendered.masks[0], rendered.masks[1]);
    expectRenderMasks(rendered, static_cast<const uint8_t*>(readBack.mapped));
    EXPECT_TRUE(host.validationErrors.empty()) << host.errorText();
    host.validationErrors.clear();
  }
}

// RecordTargets::shade: the shaded image the host copies out after each recorded frame is
// render()'s, byte for byte, twice round the ring (each frame's shading after the host's copy of
// the one before, as the viewer's blit is), from the compute pass and from the fragment pass.
TEST(GpuRecord, ShadedImageEqualsRenderWithFramesInFlight) {
  using Group = gpu::FrameOptions::ShadingGroup;
  test::HostDevice host(true, true, true);
  const Scene scene = loadScene("default");
  gpu::Renderer renderer(host.external());
  HostFrames frames(host);
  const uint32_t ring = gpu::Session::framesInFlight();
  std::vector<ReadBack> readBacks;
  for (uint32_t i = 0; i < ring; ++i) readBacks.emplace_back(host, 4 * kPixels);
  const std::vector<std::pair<std::string, Group>> cases = {
      {"cssv", Group::Row64}, {"rt", Group::Row64}, {"sm", Group::Row64}, {"cssv", Group::Fragment}};
  for (const auto& [method, group] : cases) {
    SCOPED_TRACE(method + (group == Group::Fragment ? " --shading-group fragment" : ""));
    gpu::MethodOptions options = test::singleFrame(method);
    options.frame.shadingGroup = group;
    gpu::Session session = renderer.open(scene, kWidth, kHeight, options);
    const gpu::FrameView view = sceneView(scene);
    for (uint32_t frame = 0; frame < 2 * ring; ++frame)
      frames.frame(host, frame % ring, [&](vk::CommandBuffer cmd) {
        gpu::RecordTargets targets;
        targets.shade = true;
        targets.shadedReadStages = VK_PIPELINE_STAGE_2_COPY_BIT;
        session.record(cmd, view, targets);
        const gpu::ShadedImage shaded = session.shaded();
        ASSERT_EQ(shaded.format, VK_FORMAT_R8G8B8A8_UNORM);
        copyToHost(cmd, shaded.image, vk::ImageLayout(shaded.layout), 1, readBacks[frame % ring]);
      });
    frames.finish(host);
    const gpu::Rendering rendered = session.render(view);
    ASSERT_EQ(rendered.redecidedPixels, std::vector<uint64_t>{0});  // else the shaded images may differ there
    for (const ReadBack& r : readBacks) {
      const auto* rgba = static_cast<const uint8_t*>(r.mapped);
      uint64_t differing = 0;
      for (size_t i = 0; i < kPixels; ++i)
        differing += std::memcmp(&rgba[4 * i], &rendered.shaded.pixels[3 * i], 3) != 0 || rgba[4 * i + 3] != 255;
      EXPECT_EQ(differing, 0u);
    }
    EXPECT_TRUE(host.validationErrors.empty()) << host.errorText();
    host.validationErrors.clear();
  }
}

TEST(GpuRecord, HostDepthIsRefusedNamingTheMethod) {
  test::HostDevice host(false, true, true);
  const Scene scene = loadScene("default");
  gpu::Renderer renderer(host.external());
  HostFrames frames(host);
  const vk::raii::Image depth(
      host.device, vk::ImageCreateInfo({}, vk::ImageType::e2D, vk::Format::eD32Sfloat, {kWidth, kHeight, 1}, 1, 1,
                                       vk::SampleCountFlagBits::e1, vk::ImageTiling::eOptimal,
                                       vk::ImageUsageFlagBits::eDepthStencilAttachment));
  gpu::Session session = renderer.open(scene, kWidth, kHeight, test::singleFrame("cssv"));
  frames.frame(host, 0, [&](vk::CommandBuffer cmd) {
    gpu::RecordTargets targets;
    targets.depth = *depth;
    try {
      session.record(cmd, sceneView(scene), targets);
      ADD_FAILURE() << "a host depth image was taken";
    } catch (const UnsupportedError& e) {
      EXPECT_NE(std::string(e.what()).find("method cssv cannot decide at the host's depth image"), std::string::npos)
          << e.what();
    }
  });
  frames.finish(host);
  EXPECT_THROW(session.record(VK_NULL_HANDLE, sceneView(scene)), std::invalid_argument);
  EXPECT_TRUE(host.validationErrors.empty()) << host.errorText();
}

// Without the recording's last barrier the host's copy reads the mask the method wrote unordered.
TEST(GpuRecord, WithoutTheReleaseBarrierTheHostsReadIsAHazard) {
  test::HostDevice host(false, true, true);
  const Scene scene = loadScene("default");
  gpu::Renderer renderer(host.external());
  HostFrames frames(host);
  ReadBack readBack(host, kPixels);
  gpu::Session session = renderer.open(scene, kWidth, kHeight, test::singleFrame("ptsv"));
  gpu::rendererHooks().skipMaskRelease = true;
  frames.frame(host, 0, [&](vk::CommandBuffer cmd) {
    session.record(cmd, sceneView(scene), copyReads());
    const gpu::MaskImage mask = session.mask();
    copyToHost(cmd, mask.image, vk::ImageLayout(mask.layout), 1, readBack);
  });
  gpu::rendererHooks().skipMaskRelease = false;
  frames.finish(host);
  ASSERT_FALSE(host.validationErrors.empty());
  EXPECT_NE(host.errorText().find("SYNC-HAZARD-READ-AFTER-WRITE"), std::string::npos) << host.errorText();
}

}  // namespace
}  // namespace sombra
