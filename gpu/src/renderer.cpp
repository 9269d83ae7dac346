#include "sombra/gpu/renderer.hpp"

#include <cstring>
#include <stdexcept>

#include <fmt/core.h>

#include "context.hpp"
#include "gbuffer/gbuffer_pass.hpp"
#include "methods/cpusv/cpusv_method.hpp"
#include "methods/cssv/cssv_method.hpp"
#include "methods/rt/rt_method.hpp"
#include "sombra/util/error.hpp"
#include "stage_timer.hpp"
#include "view.hpp"

namespace sombra::gpu {
namespace {

// Frames in flight: a slot's fence, command buffer and query pool are reused three frames later.
constexpr uint32_t kSlots = 3;

// Near plane relative to the scene size; the reversed float depth keeps precision far away.
constexpr float kRelativeNear = 1e-4f;

std::unique_ptr<ShadowMethod> createMethod(const Context& context, const Scene& scene, const GBufferPass& gbuffer,
                                           const ViewConstants& view, const MethodOptions& options) {
  if (options.method == "rt") return createRtMethod(context, scene, gbuffer, options.rebuildEveryFrame);
  if (options.method == "cssv") return createCssvMethod(context, scene, gbuffer, view);
  if (options.method == "cpusv") return createCpusvMethod(context, scene, gbuffer, view, options.algorithm, options.kernel);
  std::string available;
  for (const auto& name : methodNames()) available += (available.empty() ? "" : ", ") + name;
  throw InputError("--method", fmt::format("unknown GPU method '{}'; available: {}", options.method, available));
}

struct Readback {
  Buffer position, normal, triangle, mask;
};

// Copies the G-buffer and mask (all in GENERAL) into host buffers and waits for the copies.
Readback readBack(const Context& context, const GBufferTargets& t) {
  const vk::DeviceSize pixels = vk::DeviceSize(t.width) * t.height;
  const auto usage = vk::BufferUsageFlagBits::eTransferDst;
  Readback r{context.createBuffer(pixels * 16, usage, Memory::HostVisible),
             context.createBuffer(pixels * 16, usage, Memory::HostVisible),
             context.createBuffer(pixels * 4, usage, Memory::HostVisible),
             context.createBuffer(pixels, usage, Memory::HostVisible)};
  context.submitAndWait([&](vk::CommandBuffer cmd) {
    using Stage = vk::PipelineStageFlagBits2;
    using Access = vk::AccessFlagBits2;
    memoryBarrier(cmd, Stage::eComputeShader | Stage::eColorAttachmentOutput,
                  Access::eShaderStorageWrite | Access::eColorAttachmentWrite, Stage::eCopy, Access::eTransferRead);
    const vk::BufferImageCopy region(0, 0, 0, vk::ImageSubresourceLayers(vk::ImageAspectFlagBits::eColor, 0, 0, 1), {0, 0, 0},
                                     {t.width, t.height, 1});
    cmd.copyImageToBuffer(*t.position.image, vk::ImageLayout::eGeneral, *r.position.buffer, region);
    cmd.copyImageToBuffer(*t.normal.image, vk::ImageLayout::eGeneral, *r.normal.buffer, region);
    cmd.copyImageToBuffer(*t.triangle.image, vk::ImageLayout::eGeneral, *r.triangle.buffer, region);
    cmd.copyImageToBuffer(*t.mask.image, vk::ImageLayout::eGeneral, *r.mask.buffer, region);
    memoryBarrier(cmd, Stage::eCopy, Access::eTransferWrite, Stage::eHost, Access::eHostRead);
  });
  return r;
}

}  // namespace

const std::vector<std::string>& methodNames() {
  static const std::vector<std::string> names = {"rt", "cssv", "cpusv"};
  return names;
}

struct Renderer::State {
  explicit State(const DeviceOptions& options) : context(options) {}
  Context context;
};

Renderer::Renderer(const DeviceOptions& options) : state_(std::make_unique<State>(options)) {}
Renderer::~Renderer() = default;

const std::string& Renderer::deviceName() const { return state_->context.name(); }
uint64_t Renderer::validationErrors() const { return state_->context.validationErrors(); }
const std::vector<std::string>& Renderer::validationMessages() const { return state_->context.validationMessages(); }

Rendering Renderer::render(const Scene& scene, uint32_t width, uint32_t height, const MethodOptions& options) {
  if (width == 0 || height == 0) throw std::invalid_argument("the image must have at least one pixel");
  if (options.measuredFrames == 0) throw std::invalid_argument("at least one measured frame is needed");
  const Context& context = state_->context;
  const float diagonal = scene.bounds().diagonal();
  const ViewConstants view = viewConstants(scene.camera, width, height, kRelativeNear * (diagonal > 0 ? diagonal : 1.0f));

  GBufferPass gbuffer(context, scene, width, height);
  const std::unique_ptr<ShadowMethod> method = createMethod(context, scene, gbuffer, view, options);

  vk::raii::CommandBuffers commands(context.device(), vk::CommandBufferAllocateInfo(*context.commandPool(),
                                                                                    vk::CommandBufferLevel::ePrimary, kSlots));
  std::vector<vk::raii::Fence> fences;
  for (uint32_t i = 0; i < kSlots; ++i)
    fences.emplace_back(context.device(), vk::FenceCreateInfo(vk::FenceCreateFlagBits::eSignaled));
  StageTimer timer(context, kSlots);
  std::map<std::string, double> cpuSumsMs;

  const uint32_t frames = options.warmupFrames + options.measuredFrames;
  for (uint32_t frame = 0; frame < frames; ++frame) {
    const uint32_t slot = frame % kSlots;
    if (context.device().waitForFences(*fences[slot], true, UINT64_MAX) != vk::Result::eSuccess)
      throw std::runtime_error("waiting for a frame failed");
    timer.collect(slot);
    context.device().resetFences(*fences[slot]);

    const bool measured = frame >= options.warmupFrames;
    std::map<std::string, double> cpuMs;
    method->prepare(slot, cpuMs);
    if (measured)
      for (const auto& [stage, ms] : cpuMs) cpuSumsMs[stage] += ms;

    vk::raii::CommandBuffer& cmd = commands[slot];
    cmd.reset();
    cmd.begin(vk::CommandBufferBeginInfo(vk::CommandBufferUsageFlagBits::eOneTimeSubmit));
    timer.begin(*cmd, slot, measured);
    gbuffer.record(*cmd, view);
    timer.mark(*cmd, slot, "gbuffer");
    method->record(*cmd, slot, timer);
    cmd.end();
    const vk::CommandBuffer handle = *cmd;
    context.queue().submit(vk::SubmitInfo({}, {}, handle), *fences[slot]);
  }
  for (uint32_t slot = 0; slot < kSlots; ++slot) {
    if (context.device().waitForFences(*fences[slot], true, UINT64_MAX) != vk::Result::eSuccess)
      throw std::runtime_error("waiting for a frame failed");
    timer.collect(slot);
  }

  Rendering r;
  r.stageMs = timer.meansMs();
  for (const auto& [stage, sum] : cpuSumsMs) r.stageMs[stage] = sum / options.measuredFrames;
  r.memoryBytes["gbuffer"] = gbuffer.targets().bytes() + gbuffer.sceneBytes();
  r.memoryBytes[options.method] = method->memoryBytes();

  const GBufferTargets& t = gbuffer.targets();
  const Readback back = readBack(context, t);
  const size_t pixels = size_t(width) * height;
  GBuffer& g = r.gbuffer;
  g.width = width;
  g.height = height;
  g.position.resize(pixels);
  g.normal.resize(pixels);
  g.triangle.resize(pixels);
  r.mask.resize(pixels);
  const auto* position = static_cast<const glm::vec4*>(back.position.mapped);
  const auto* normal = static_cast<const glm::vec4*>(back.normal.mapped);
  const auto* mask = static_cast<const uint8_t*>(back.mask.mapped);
  std::memcpy(g.triangle.data(), back.triangle.mapped, pixels * sizeof(uint32_t));
  for (size_t i = 0; i < pixels; ++i) {
    g.position[i] = glm::vec3(position[i]);
    g.normal[i] = glm::vec3(normal[i]);
    r.mask[i] = mask[i] >= 128 ? 1 : 0;
  }
  return r;
}

}  // namespace sombra::gpu
