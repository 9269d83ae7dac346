#include "sombra/gpu/renderer.hpp"

#include <cstring>
#include <stdexcept>

#include "context.hpp"
#include "gbuffer/gbuffer_pass.hpp"
#include "methods/registry.hpp"
#include "shading/shading_pass.hpp"
#include "stage_timer.hpp"
#include "view.hpp"

namespace sombra::gpu {
namespace {

// Frames in flight: a slot's fence, command buffer and query pool are reused three frames later.
constexpr uint32_t kSlots = 3;

// Near plane relative to the scene size; the reversed float depth keeps precision far away.
constexpr float kRelativeNear = 1e-4f;

// The method's own time: everything but the G-buffer and the shading.
void addShadowTime(std::map<std::string, double>& stageMs) {
  if (stageMs.count("total") == 0) return;
  stageMs["shadow"] = stageMs["total"] - stageMs["gbuffer"] - stageMs["shading"];
}

// A method set up for one scene and image size, and the ring of frames it renders.
class FrameLoop {
 public:
  FrameLoop(const Context& context, const Scene& scene, uint32_t width, uint32_t height, const MethodOptions& options)
      : context_(context),
        scene_(scene),
        width_(width),
        height_(height),
        gbuffer_(context, scene, width, height),
        method_(createMethod(context, scene, gbuffer_, options)),
        shading_(context, scene, gbuffer_),
        commands_(context.device(),
                  vk::CommandBufferAllocateInfo(*context.commandPool(), vk::CommandBufferLevel::ePrimary, kSlots)),
        timer_(context, kSlots) {
    for (uint32_t i = 0; i < kSlots; ++i)
      fences_.emplace_back(context.device(), vk::FenceCreateInfo(vk::FenceCreateFlagBits::eSignaled));
  }

  // Frames still running when an exception leaves the loop must not lose their resources.
  ~FrameLoop() {
    try {
      context_.device().waitIdle();
    } catch (const vk::SystemError&) {
    }
  }
  FrameLoop(const FrameLoop&) = delete;
  FrameLoop& operator=(const FrameLoop&) = delete;

  // Records and submits one frame through `camera`; its times count for `frame`
  // (StageTimer::kWarmup: not at all).
  void submit(const Camera& camera, uint32_t frame) {
    const float diagonal = scene_.bounds().diagonal();
    const ViewConstants view = viewConstants(camera, width_, height_, kRelativeNear * (diagonal > 0 ? diagonal : 1.0f));
    const uint32_t slot = submitted_ % kSlots;
    ++submitted_;
    wait(slot);
    context_.device().resetFences(*fences_[slot]);

    std::map<std::string, double> cpuMs;
    method_->prepare(slot, cpuMs);
    if (frame != StageTimer::kWarmup) {
      CpuSums& sums = cpuSums_[frame];
      for (const auto& [stage, ms] : cpuMs) sums.ms[stage] += ms;
      ++sums.submissions;
    }

    vk::raii::CommandBuffer& cmd = commands_[slot];
    cmd.reset();
    cmd.begin(vk::CommandBufferBeginInfo(vk::CommandBufferUsageFlagBits::eOneTimeSubmit));
    timer_.begin(*cmd, slot, frame);
    gbuffer_.record(*cmd, view);
    timer_.mark(*cmd, slot, "gbuffer");
    method_->record(*cmd, slot, timer_, view);
    shading_.record(*cmd);
    timer_.mark(*cmd, slot, "shading");
    cmd.end();
    const vk::CommandBuffer handle = *cmd;
    context_.queue().submit(vk::SubmitInfo({}, {}, handle), *fences_[slot]);
  }

  // Waits for every submitted frame and collects its times.
  void finish() {
    for (uint32_t slot = 0; slot < kSlots; ++slot) wait(slot);
  }

  // Stage means of one frame index (GPU and CPU stages), after finish().
  std::map<std::string, double> frameStageMs(uint32_t frame) const {
    std::map<std::string, double> ms = timer_.frameMeansMs(frame);
    const auto cpu = cpuSums_.find(frame);
    if (cpu != cpuSums_.end())
      for (const auto& [stage, sum] : cpu->second.ms) ms[stage] = sum / cpu->second.submissions;
    addShadowTime(ms);
    return ms;
  }

  std::map<std::string, uint64_t> memoryBytes(const std::string& method) const {
    return {{"gbuffer", gbuffer_.targets().bytes() + gbuffer_.sceneBytes() + shading_.memoryBytes()},
            {method, method_->memoryBytes()}};
  }

  // The G-buffer, mask and shaded image of the last frame, after finish().
  void readBack(Rendering& r) const;

 private:
  struct CpuSums {
    std::map<std::string, double> ms;
    uint32_t submissions = 0;
  };

  void wait(uint32_t slot) {
    if (context_.device().waitForFences(*fences_[slot], true, UINT64_MAX) != vk::Result::eSuccess)
      throw std::runtime_error("waiting for a frame failed");
    timer_.collect(slot);
  }

  const Context& context_;
  const Scene& scene_;
  uint32_t width_, height_;
  GBufferPass gbuffer_;
  std::unique_ptr<ShadowMethod> method_;
  ShadingPass shading_;
  vk::raii::CommandBuffers commands_;
  std::vector<vk::raii::Fence> fences_;
  StageTimer timer_;
  std::map<uint32_t, CpuSums> cpuSums_;
  uint64_t submitted_ = 0;
};

void FrameLoop::readBack(Rendering& r) const {
  const GBufferTargets& t = gbuffer_.targets();
  const size_t pixels = size_t(t.width) * t.height;
  const auto usage = vk::BufferUsageFlagBits::eTransferDst;
  const Buffer position = context_.createBuffer(pixels * 16, usage, Memory::HostVisible);
  const Buffer normal = context_.createBuffer(pixels * 16, usage, Memory::HostVisible);
  const Buffer triangle = context_.createBuffer(pixels * 4, usage, Memory::HostVisible);
  const Buffer mask = context_.createBuffer(pixels, usage, Memory::HostVisible);
  const Buffer shaded = context_.createBuffer(pixels * 4, usage, Memory::HostVisible);
  context_.submitAndWait([&](vk::CommandBuffer cmd) {
    using Stage = vk::PipelineStageFlagBits2;
    using Access = vk::AccessFlagBits2;
    memoryBarrier(cmd, Stage::eComputeShader | Stage::eColorAttachmentOutput,
                  Access::eShaderStorageWrite | Access::eColorAttachmentWrite, Stage::eCopy, Access::eTransferRead);
    const vk::BufferImageCopy region(0, 0, 0, vk::ImageSubresourceLayers(vk::ImageAspectFlagBits::eColor, 0, 0, 1),
                                     {0, 0, 0}, {t.width, t.height, 1});
    cmd.copyImageToBuffer(*t.position.image, vk::ImageLayout::eGeneral, *position.buffer, region);
    cmd.copyImageToBuffer(*t.normal.image, vk::ImageLayout::eGeneral, *normal.buffer, region);
    cmd.copyImageToBuffer(*t.triangle.image, vk::ImageLayout::eGeneral, *triangle.buffer, region);
    cmd.copyImageToBuffer(*t.mask.image, vk::ImageLayout::eGeneral, *mask.buffer, region);
    cmd.copyImageToBuffer(*shading_.shaded().image, vk::ImageLayout::eGeneral, *shaded.buffer, region);
    memoryBarrier(cmd, Stage::eCopy, Access::eTransferWrite, Stage::eHost, Access::eHostRead);
  });

  GBuffer& g = r.gbuffer;
  g.width = t.width;
  g.height = t.height;
  g.position.resize(pixels);
  g.normal.resize(pixels);
  g.triangle.resize(pixels);
  r.mask.resize(pixels);
  r.shaded = sombra::Image(t.width, t.height, 3);
  const auto* positions = static_cast<const glm::vec4*>(position.mapped);
  const auto* normals = static_cast<const glm::vec4*>(normal.mapped);
  const auto* masks = static_cast<const uint8_t*>(mask.mapped);
  const auto* colors = static_cast<const uint8_t*>(shaded.mapped);
  std::memcpy(g.triangle.data(), triangle.mapped, pixels * sizeof(uint32_t));
  for (size_t i = 0; i < pixels; ++i) {
    g.position[i] = glm::vec3(positions[i]);
    g.normal[i] = glm::vec3(normals[i]);
    r.mask[i] = masks[i] >= 128 ? 1 : 0;
    std::memcpy(&r.shaded.pixels[3 * i], &colors[4 * i], 3);
  }
}

}  // namespace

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
  FrameLoop loop(state_->context, scene, width, height, options);
  for (uint32_t frame = 0; frame < options.warmupFrames; ++frame) loop.submit(scene.camera, StageTimer::kWarmup);
  for (uint32_t frame = 0; frame < options.measuredFrames; ++frame) loop.submit(scene.camera, 0);
  loop.finish();
  Rendering r;
  r.stageMs = loop.frameStageMs(0);
  r.memoryBytes = loop.memoryBytes(options.method);
  loop.readBack(r);
  return r;
}

PathTimes Renderer::renderPath(const Scene& scene, uint32_t width, uint32_t height, const MethodOptions& options,
                               const std::vector<Camera>& cameras, uint32_t repeat, const Progress& progress) {
  if (width == 0 || height == 0) throw std::invalid_argument("the image must have at least one pixel");
  if (cameras.empty()) throw std::invalid_argument("a camera path needs at least one camera");
  if (repeat == 0) throw std::invalid_argument("every camera must be rendered at least once");
  FrameLoop loop(state_->context, scene, width, height, options);
  const uint32_t total = options.warmupFrames + uint32_t(cameras.size()) * repeat;
  uint32_t done = 0;
  for (uint32_t frame = 0; frame < options.warmupFrames; ++frame) {
    loop.submit(cameras.front(), StageTimer::kWarmup);
    if (progress) progress(++done, total);
  }
  for (uint32_t frame = 0; frame < cameras.size(); ++frame)
    for (uint32_t r = 0; r < repeat; ++r) {
      loop.submit(cameras[frame], frame);
      if (progress) progress(++done, total);
    }
  loop.finish();
  PathTimes times;
  for (uint32_t frame = 0; frame < cameras.size(); ++frame) times.frameStageMs.push_back(loop.frameStageMs(frame));
  times.memoryBytes = loop.memoryBytes(options.method);
  return times;
}

}  // namespace sombra::gpu
