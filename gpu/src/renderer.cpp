#include "sombra/gpu/renderer.hpp"

#include <array>
#include <cmath>
#include <cstring>
#include <limits>
#include <optional>
#include <span>
#include <stdexcept>

#include <fmt/format.h>

#include "context.hpp"
#include "frame_inputs.hpp"
#include "gbuffer/gbuffer_pass.hpp"
#include "mask_values.hpp"
#include "methods/ofts/ofts_coverage.hpp"
#include "methods/registry.hpp"
#include "near_plane.hpp"
#include "redecision/doubt_counter.hpp"
#include "renderer_hooks.hpp"
#include "scene_resources.hpp"
#include "shading/shading_pass.hpp"
#include "sombra/gpu/input_names.hpp"
#include "sombra/gpu/stages.hpp"
#include "sombra/util/check.hpp"
#include "sombra/util/error.hpp"
#include "sombra/util/timer.hpp"
#include "stage_timer.hpp"
#include "view.hpp"

namespace sombra::gpu {
namespace {

// The method's own time: everything but the G-buffer and the shading.
void addShadowTime(std::map<std::string, double>& stageMs) {
  if (stageMs.count(stage::kTotal) == 0) return;
  stageMs[stage::kShadow] = stageMs[stage::kTotal] - stageMs[stage::kGBuffer] - stageMs[stage::kShading];
}

void validateLights(const std::vector<glm::vec4>& lights) {
  if (lights.empty()) throw InputError(input::kLight, "a frame needs at least one light");
  for (const glm::vec4& l : lights)
    if (!std::isfinite(l.x) || !std::isfinite(l.y) || !std::isfinite(l.z) || !(l.w >= 0.0f) || !std::isfinite(l.w) ||
        (l.w == 0.0f && l.x == 0.0f && l.y == 0.0f && l.z == 0.0f))
      throw InputError(input::kLight, fmt::format("light ({}, {}, {}, {}) is not a point (w > 0) or a direction (w = 0)",
                                                  l.x, l.y, l.z, l.w));
}

// Per light, the pixels (indices into the image) a frame's masks leave in doubt.
using DoubtfulPixels = std::vector<std::vector<uint32_t>>;

// A method set up for one scene, image size and light count, and the ring of frames it renders.
class FrameLoop {
 public:
  // `countDoubts`: every frame counts its doubtful pixels on the GPU (frameCounts()'s
  // "redecided_pixels"), for frames that are not read back.
  FrameLoop(const Context& context, SceneResources& scene, uint32_t width, uint32_t height, uint32_t lightCount,
            const MethodOptions& options, bool countDoubts = false)
      : context_(context),
        scene_(scene),
        width_(width),
        height_(height),
        options_(options),
        gbuffer_(context, scene, width, height, lightCount, options.frame.gbufferPlanes),
        method_(createMethod(context, scene, gbuffer_, options)),
        shading_(context, scene, gbuffer_, options.frame.shadingGroup),
        doubts_(countDoubts ? std::make_unique<DoubtCounter>(context, gbuffer_) : nullptr),
        commands_(context.device(), vk::CommandBufferAllocateInfo(*context.commandPool(),
                                                                  vk::CommandBufferLevel::ePrimary, kFramesInFlight)),
        timing_(options.timing),
        timer_(context, kFramesInFlight, options.timing != Timing::Off),
        untimed_(context, kFramesInFlight, false) {
    for (uint32_t i = 0; i < kFramesInFlight; ++i)
      fences_.emplace_back(context.device(), vk::FenceCreateInfo(vk::FenceCreateFlagBits::eSignaled));
    slotFrame_.fill(StageTimer::kWarmup);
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

  // Records and submits one frame of `frame`, twice with Timing::Both (timed stage by stage and as
  // a whole, which first alternating from call to call, so that neither always finds the caches
  // the other left); its times count for `index` (StageTimer::kWarmup: not at all). With `given`,
  // its samples replace the rasterized colour images of the G-buffer (checkGivenGBuffer() has
  // accepted it); the depth stays the rasterized one.
  void submit(const FrameView& world, uint32_t index, const GBuffer* given = nullptr) {
    if (timing_ != Timing::Both) {
      submit(world, index, given, timing_ == Timing::Frame ? FrameTiming::WholeFrame : FrameTiming::PerStage);
      return;
    }
    const bool stagesFirst = (bothCalls_++ % 2) == 0;
    submit(world, index, given, stagesFirst ? FrameTiming::PerStage : FrameTiming::WholeFrame);
    submit(world, index, given, stagesFirst ? FrameTiming::WholeFrame : FrameTiming::PerStage);
  }

  void submit(const FrameView& world, uint32_t index, const GBuffer* given, FrameTiming timing) {
    const uint32_t slot = submitted_ % kFramesInFlight;
    wait(slot);
    // Until the submission the slot's fence stays signalled: a frame that throws while it is set up
    // (an InputError of the view, e.g. forced z-pass where it cannot count) leaves the loop usable.
    vk::raii::CommandBuffer& cmd = commands_[slot];
    try {
      const FrameView frame = localFrame(world);
      const ViewConstants view = viewOf(frame);
      cmd.reset();
      cmd.begin(vk::CommandBufferBeginInfo(vk::CommandBufferUsageFlagBits::eOneTimeSubmit));
      timer_.begin(*cmd, slot, index, timing);
      recordShadows(*cmd, slot, world, frame, view, index, given, timer_, shadingReadsMask());
      shading_.record(*cmd, slot, frame.lights);
      timer_.mark(*cmd, slot, stage::kShading);
      timer_.end(*cmd, slot);
      if (doubts_) doubts_->record(*cmd, slot);
      cmd.end();
    } catch (...) {
      timer_.abandon(slot);
      throw;
    }
    ++submitted_;
    slotFrame_[slot] = index;
    context_.device().resetFences(*fences_[slot]);
    const vk::CommandBuffer handle = *cmd;
    context_.queue().submit(vk::SubmitInfo({}, {}, handle), *fences_[slot]);
  }

  // Session::record(): the shadow work of a frame into the host's command buffer, untimed, in the
  // next slot of the ring, whose previous frame the host has seen complete (the contract).
  void record(vk::CommandBuffer cmd, const FrameView& world, const RecordTargets& targets) {
    const uint32_t slot = submitted_ % kFramesInFlight;
    wait(slot);  // a frame render() submitted in this slot (already complete: render() finishes)
    const FrameView frame = localFrame(world);
    recordShadows(cmd, slot, world, frame, viewOf(frame), StageTimer::kWarmup, nullptr, untimed_, targets);
    if (targets.shade) recordShading(cmd, slot, frame, targets);
    ++submitted_;
  }

  const Image& maskImage() const { return gbuffer_.targets().mask; }
  const Image& shadedImage() const { return shading_.shaded(); }

  // The shading pass's read of the masks, as render() asks for it.
  RecordTargets shadingReadsMask() const {
    RecordTargets t;
    t.maskReadStages = VkPipelineStageFlags2(shading_.readStage());
    t.maskReadAccess = VK_ACCESS_2_SHADER_STORAGE_READ_BIT;
    return t;
  }

  // Waits for the frames in flight, moves the scene's positions (SceneResources::updatePositions)
  // and brings the G-buffer pass (GBufferPass::positionsMoved) and the method up to date: its own
  // positionsMoved(), else a new method on the moved scene, whose set-up time in ms it returns.
  std::optional<double> updatePositions(std::span<const glm::vec3> world) {
    finish();
    if (!method_->updatesOnMove()) method_.reset();
    scene_.updatePositions(world);
    gbuffer_.positionsMoved();
    if (method_ && !method_->positionsMoved()) method_.reset();
    if (method_) return std::nullopt;
    const Timer setUp;
    method_ = createMethod(context_, scene_, gbuffer_, options_);
    return setUp.milliseconds();
  }

  // Waits for every submitted frame and collects its times.
  void finish() {
    for (uint32_t slot = 0; slot < kFramesInFlight; ++slot) wait(slot);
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

  // Drops the times of frame index `frame`, after frameStageMs().
  void forget(uint32_t frame) {
    timer_.forget(frame);
    cpuSums_.erase(frame);
    countSums_.erase(frame);
  }

  uint32_t lightCount() const { return gbuffer_.targets().lightCount; }

  // The method's mean counts of one frame index, after finish().
  std::map<std::string, double> frameCounts(uint32_t frame) const {
    std::map<std::string, double> counts;
    const auto found = countSums_.find(frame);
    if (found != countSums_.end())
      for (const auto& [name, sum] : found->second.ms) counts[name] = sum / found->second.submissions;
    return counts;
  }

  std::map<std::string, uint64_t> memoryBytes(Method method) const {
    return {{stage::kGBuffer, gbuffer_.targets().bytes() + gbuffer_.planeBytes() + scene_.geometryBytes() + shading_.memoryBytes() +
                            (doubts_ ? doubts_->memoryBytes() : 0)},
            {methodName(method), method_->memoryBytes()}};
  }

  // The G-buffer, masks and shaded image of the last frame, after finish(), and the pixels each
  // mask leaves in doubt (1 in r.masks until they are decided).
  DoubtfulPixels readBack(Rendering& r) const;

  // After finish(): writes `masks` (0 or 1 per pixel, one per light) over the mask layers, shades
  // the frame of `world` again with them and reads the shaded image back into `shaded`.
  void reshade(const FrameView& world, const std::vector<std::vector<uint8_t>>& masks, sombra::Image& shaded);

  // Throws std::invalid_argument unless `given` is a G-buffer of this loop's size whose hit
  // samples name scene triangles and have finite positions and normals.
  void checkGivenGBuffer(const GBuffer& given) const;

 private:
  // `world` with camera and lights moved into the scene's local frame, where methods, G-buffer
  // and shading work.
  FrameView localFrame(const FrameView& world) const {
    SOMBRA_CHECK_EQ(world.lights.size(), gbuffer_.targets().lightCount);
    FrameView frame = world;
    frame.camera.position = scene_.frame().toLocal(world.camera.position);
    for (glm::vec4& light : frame.lights) light = scene_.frame().toLocal(light);
    return frame;
  }
  ViewConstants viewOf(const FrameView& frame) const {
    return viewConstants(frame.camera, width_, height_, nearPlane(scene_, frame.camera, width_, height_));
  }

  // What record() records and render() records first: the methods' host work for the slot, the
  // G-buffer (with `given`, its samples over the rasterized colour images), every light's passes,
  // and the mask's release to the reads `targets` names (releaseMask()). Times count for `index`.
  void recordShadows(vk::CommandBuffer cmd, uint32_t slot, const FrameView& world, const FrameView& frame,
                     const ViewConstants& view, uint32_t index, const GBuffer* given, StageTimer& timer,
                     const RecordTargets& targets) {
    std::map<std::string, double> cpuMs;
    method_->prepare(slot, view, frame.lights, cpuMs);
    if (index != StageTimer::kWarmup) {
      CpuSums& sums = cpuSums_[index];
      for (const auto& [stage, ms] : cpuMs) sums.ms[stage] += ms;
      ++sums.submissions;
    }
    gbuffer_.record(cmd, view);
    if (given) recordGivenGBuffer(cmd, slot, *given);
    timer.mark(cmd, slot, stage::kGBuffer);
    std::map<std::string, double> counts;
    const bool perLight = frame.lights.size() > 1;
    for (uint32_t light = 0; light < frame.lights.size(); ++light) {
      if (perLight) timer.attribute(slot, light);
      method_->record(FrameInputs{cmd, slot, timer, view, frame.lights[light], world.lights[light], light, counts});
      if (rendererHooks().forceDoubt) recordForcedDoubt(cmd, light, rendererHooks().forceDoubt(light));
    }
    timer.attribute(slot, StageTimer::kNoLight);
    if (index != StageTimer::kWarmup) {
      CpuSums& sums = countSums_[index];
      for (const auto& [name, count] : counts) sums.ms[name] += count;
      ++sums.submissions;
    }
    releaseMask(cmd, targets);
  }

  // The last barrier of a recorded frame: the methods' mask writes (compute shader storage or
  // colour attachment) made visible to the reads `targets` names, in sombra's mask or, copied
  // there, in the host's (RecordTargets' contract).
  void releaseMask(vk::CommandBuffer cmd, const RecordTargets& targets) const {
    using Stage = vk::PipelineStageFlagBits2;
    using Access = vk::AccessFlagBits2;
    const auto color = vk::ImageAspectFlagBits::eColor;
    const Image& mask = gbuffer_.targets().mask;
    const vk::PipelineStageFlags2 writes = Stage::eComputeShader | Stage::eColorAttachmentOutput;
    const vk::AccessFlags2 written = Access::eShaderStorageWrite | Access::eColorAttachmentWrite;
    const bool release = !rendererHooks().skipMaskRelease;
    const auto readStages = vk::PipelineStageFlags2(targets.maskReadStages);
    const auto readAccess = vk::AccessFlags2(targets.maskReadAccess);
    if (targets.mask == VK_NULL_HANDLE) {
      if (release)
        imageBarrier(cmd, *mask.image, color, vk::ImageLayout::eGeneral, vk::ImageLayout::eGeneral, writes, written,
                     readStages, readAccess);
      return;
    }
    const vk::Image host(targets.mask);
    imageBarrier(cmd, *mask.image, color, vk::ImageLayout::eGeneral, vk::ImageLayout::eGeneral, writes, written,
                 Stage::eCopy, Access::eTransferRead);
    imageBarrier(cmd, host, color, vk::ImageLayout(targets.maskLayout), vk::ImageLayout::eTransferDstOptimal,
                 Stage::eAllCommands, Access::eMemoryRead | Access::eMemoryWrite, Stage::eCopy, Access::eTransferWrite);
    const GBufferTargets& t = gbuffer_.targets();
    const vk::ImageSubresourceLayers layers(color, 0, 0, t.lightCount);
    cmd.copyImage(*mask.image, vk::ImageLayout::eGeneral, host, vk::ImageLayout::eTransferDstOptimal,
                  vk::ImageCopy(layers, {0, 0, 0}, layers, {0, 0, 0}, {t.width, t.height, 1}));
    if (release)
      imageBarrier(cmd, host, color, vk::ImageLayout::eTransferDstOptimal, vk::ImageLayout(targets.maskFinalLayout),
                   Stage::eCopy, Access::eTransferWrite, readStages, readAccess);
  }

  // record()'s shading (RecordTargets::shade): after the host's reads of the last frame's shaded
  // image (a write-after-read: an execution dependency; the pass's own barrier orders its reads of
  // the masks), then released to the host's reads of this one.
  void recordShading(vk::CommandBuffer cmd, uint32_t slot, const FrameView& frame, const RecordTargets& targets) const {
    const vk::Image shaded = *shading_.shaded().image;
    const auto color = vk::ImageAspectFlagBits::eColor;
    const auto readStages = vk::PipelineStageFlags2(targets.shadedReadStages);
    imageBarrier(cmd, shaded, color, vk::ImageLayout::eGeneral, vk::ImageLayout::eGeneral, readStages, {},
                 shading_.writeStage(), shading_.writeAccess());
    shading_.record(cmd, slot, frame.lights);
    imageBarrier(cmd, shaded, color, vk::ImageLayout::eGeneral, vk::ImageLayout::eGeneral, shading_.writeStage(),
                 shading_.writeAccess(), readStages, vk::AccessFlags2(targets.shadedReadAccess));
  }

  // Uploads `given` (in the local frame) through the slot's staging buffer over the colour images
  // the G-buffer pass wrote, and makes the copies visible to every later pass.
  void recordGivenGBuffer(vk::CommandBuffer cmd, uint32_t slot, const GBuffer& given);
  // A given sample in the local frame, its w a bound on its distance from the plane of its
  // triangle (G-buffer positions' w, gbuffer_sample.glslh): the methods decide for the points of
  // that plane within it, as for a rasterized sample.
  glm::vec4 givenSample(const glm::vec3& world, uint32_t triangle) const;
  // RendererHooks::forceDoubt: kMaskDoubt over `pixels` of layer `light`, after the method's writes.
  void recordForcedDoubt(vk::CommandBuffer cmd, uint32_t light, const std::vector<uint32_t>& pixels);

  struct CpuSums {
    std::map<std::string, double> ms;
    uint32_t submissions = 0;
  };

  void wait(uint32_t slot) {
    if (context_.device().waitForFences(*fences_[slot], true, UINT64_MAX) != vk::Result::eSuccess)
      throw std::runtime_error("waiting for a frame failed");
    timer_.collect(slot);
    if (doubts_ && slotFrame_[slot] != StageTimer::kWarmup) {
      uint64_t doubtful = 0;
      for (const uint32_t count : doubts_->counts(slot)) doubtful += count;
      countSums_[slotFrame_[slot]].ms[count::kRedecidedPixels] += double(doubtful);
    }
    if (slotFrame_[slot] != StageTimer::kWarmup) method_->addWorkCounts(slot, countSums_[slotFrame_[slot]].ms);
    slotFrame_[slot] = StageTimer::kWarmup;
  }

  const Context& context_;
  SceneResources& scene_;
  uint32_t width_, height_;
  MethodOptions options_;
  GBufferPass gbuffer_;
  std::unique_ptr<ShadowMethod> method_;
  ShadingPass shading_;
  std::unique_ptr<DoubtCounter> doubts_;  // with countDoubts
  vk::raii::CommandBuffers commands_;
  std::vector<vk::raii::Fence> fences_;
  Timing timing_;
  StageTimer timer_;
  StageTimer untimed_;  // disabled: record()'s frames are the host's, their times unread
  std::map<uint32_t, CpuSums> cpuSums_;
  std::map<uint32_t, CpuSums> countSums_;  // the methods' counts, as the CPU times
  std::vector<Buffer> givenUploads_;        // per slot, made with the first given G-buffer
  Buffer doubtByte_;                        // kMaskDoubt as the mask stores it, for forced doubt
  std::array<uint32_t, kFramesInFlight> slotFrame_{};  // the frame index each slot last held
  uint64_t submitted_ = 0;
  uint64_t bothCalls_ = 0;  // Timing::Both: which timing goes first
};

void FrameLoop::checkGivenGBuffer(const GBuffer& given) const {
  const size_t pixels = size_t(width_) * height_;
  if (given.width != width_ || given.height != height_ || given.position.size() != pixels ||
      given.normal.size() != pixels || given.triangle.size() != pixels)
    throw std::invalid_argument(fmt::format("the given G-buffer is {}x{} with {}/{}/{} samples, the session {}x{}",
                                            given.width, given.height, given.position.size(), given.normal.size(),
                                            given.triangle.size(), width_, height_));
  for (size_t i = 0; i < pixels; ++i) {
    const uint32_t t = given.triangle[i];
    if (t == GBuffer::kNoHit) continue;
    if (t >= scene_.triangleCount())
      throw std::invalid_argument(fmt::format("the given G-buffer's pixel ({}, {}) names triangle {} of {}",
                                              i % width_, i / width_, t, scene_.triangleCount()));
    const glm::vec3 &p = given.position[i], &n = given.normal[i];
    if (!std::isfinite(p.x + p.y + p.z) || !std::isfinite(n.x + n.y + n.z))
      throw std::invalid_argument(
          fmt::format("the given G-buffer's pixel ({}, {}) has a position or normal that is not finite", i % width_,
                      i / width_));
  }
}

glm::vec4 FrameLoop::givenSample(const glm::vec3& world, uint32_t triangle) const {
  const Scene& local = scene_.frame().scene;
  const glm::vec3 p = scene_.frame().toLocal(world);
  const glm::uvec3 corners = local.triangles[triangle];
  const glm::dvec3 a(local.positions[corners.x]);
  const glm::dvec3 n =
      glm::cross(glm::dvec3(local.positions[corners.y]) - a, glm::dvec3(local.positions[corners.z]) - a);
  const double length = glm::length(n);
  const double off = length > 0.0 ? std::abs(glm::dot(n, glm::dvec3(p) - a)) / length : 0.0;
  const double bound = 1.01 * off + 4.0 * double(std::numeric_limits<float>::epsilon()) * glm::length(glm::dvec3(p));
  return glm::vec4(p, length > 0.0 ? float(bound) : std::numeric_limits<float>::infinity());
}

void FrameLoop::recordGivenGBuffer(vk::CommandBuffer cmd, uint32_t slot, const GBuffer& given) {
  const GBufferTargets& t = gbuffer_.targets();
  const size_t pixels = size_t(t.width) * t.height;
  if (givenUploads_.empty())
    for (uint32_t i = 0; i < kFramesInFlight; ++i)
      givenUploads_.push_back(context_.createBuffer(pixels * (16 + 16 + 4), vk::BufferUsageFlagBits::eTransferSrc,
                                                    Memory::HostVisible, "given G-buffer upload"));
  const Buffer& upload = givenUploads_[slot];
  auto* positions = static_cast<glm::vec4*>(upload.mapped);
  auto* normals = positions + pixels;
  auto* triangles = reinterpret_cast<uint32_t*>(normals + pixels);
  for (size_t i = 0; i < pixels; ++i) {
    const bool hit = given.triangle[i] != GBuffer::kNoHit;
    positions[i] = hit ? givenSample(given.position[i], given.triangle[i]) : glm::vec4(0.0f);
    normals[i] = hit ? glm::vec4(given.normal[i], 0.0f) : glm::vec4(0.0f);
    triangles[i] = given.triangle[i];
  }
  using Stage = vk::PipelineStageFlagBits2;
  using Access = vk::AccessFlagBits2;
  memoryBarrier(cmd, Stage::eColorAttachmentOutput | Stage::eComputeShader,
                Access::eColorAttachmentWrite | Access::eShaderStorageWrite, Stage::eCopy, Access::eTransferWrite);
  const auto region = [&](vk::DeviceSize offset) {
    return vk::BufferImageCopy(offset, 0, 0, vk::ImageSubresourceLayers(vk::ImageAspectFlagBits::eColor, 0, 0, 1),
                               {0, 0, 0}, {t.width, t.height, 1});
  };
  cmd.copyBufferToImage(*upload.buffer, *t.position.image, vk::ImageLayout::eGeneral, region(0));
  cmd.copyBufferToImage(*upload.buffer, *t.normal.image, vk::ImageLayout::eGeneral, region(pixels * 16));
  cmd.copyBufferToImage(*upload.buffer, *t.triangle.image, vk::ImageLayout::eGeneral, region(pixels * 32));
  memoryBarrier(cmd, Stage::eCopy, Access::eTransferWrite, Stage::eAllCommands, Access::eMemoryRead);
}

void FrameLoop::recordForcedDoubt(vk::CommandBuffer cmd, uint32_t light, const std::vector<uint32_t>& pixels) {
  if (pixels.empty()) return;
  if (!doubtByte_.mapped) {
    doubtByte_ = context_.createBuffer(4, vk::BufferUsageFlagBits::eTransferSrc, Memory::HostVisible, "forced doubt");
    std::memset(doubtByte_.mapped, maskByte(kMaskDoubt), 4);
  }
  std::vector<vk::BufferImageCopy> regions;
  for (const uint32_t i : pixels)
    regions.emplace_back(0, 0, 0, vk::ImageSubresourceLayers(vk::ImageAspectFlagBits::eColor, 0, light, 1),
                         vk::Offset3D(int32_t(i % width_), int32_t(i / width_), 0), vk::Extent3D(1, 1, 1));
  using Stage = vk::PipelineStageFlagBits2;
  using Access = vk::AccessFlagBits2;
  memoryBarrier(cmd, Stage::eComputeShader | Stage::eColorAttachmentOutput,
                Access::eShaderStorageWrite | Access::eColorAttachmentWrite, Stage::eCopy, Access::eTransferWrite);
  cmd.copyBufferToImage(*doubtByte_.buffer, *gbuffer_.targets().mask.image, vk::ImageLayout::eGeneral, regions);
  memoryBarrier(cmd, Stage::eCopy, Access::eTransferWrite, Stage::eAllCommands,
                Access::eMemoryRead | Access::eMemoryWrite);
}

void FrameLoop::reshade(const FrameView& world, const std::vector<std::vector<uint8_t>>& masks, sombra::Image& shaded) {
  const GBufferTargets& t = gbuffer_.targets();
  const size_t pixels = size_t(t.width) * t.height;
  SOMBRA_CHECK_EQ(masks.size(), t.lightCount);
  const Buffer upload =
      context_.createBuffer(pixels * t.lightCount, vk::BufferUsageFlagBits::eTransferSrc, Memory::HostVisible);
  auto* bytes = static_cast<uint8_t*>(upload.mapped);
  for (uint32_t light = 0; light < t.lightCount; ++light)
    for (size_t i = 0; i < pixels; ++i) bytes[light * pixels + i] = maskByte(masks[light][i] ? kMaskLit : kMaskShadow);
  const Buffer readBack = context_.createBuffer(pixels * 4, vk::BufferUsageFlagBits::eTransferDst, Memory::HostVisible);
  std::vector<glm::vec4> lights;
  for (const glm::vec4& light : world.lights) lights.push_back(scene_.frame().toLocal(light));
  context_.submitAndWait([&](vk::CommandBuffer cmd) {
    using Stage = vk::PipelineStageFlagBits2;
    using Access = vk::AccessFlagBits2;
    memoryBarrier(cmd, Stage::eAllCommands, Access::eMemoryRead | Access::eMemoryWrite, Stage::eCopy,
                  Access::eTransferWrite);
    const vk::BufferImageCopy layers(
        0, 0, 0, vk::ImageSubresourceLayers(vk::ImageAspectFlagBits::eColor, 0, 0, t.lightCount), {0, 0, 0},
        {t.width, t.height, 1});
    cmd.copyBufferToImage(*upload.buffer, *t.mask.image, vk::ImageLayout::eGeneral, layers);
    memoryBarrier(cmd, Stage::eCopy, Access::eTransferWrite, shading_.readStage(), Access::eShaderStorageRead);
    // Every slot's frame has completed (finish()), so slot 0's lights may be overwritten.
    shading_.record(cmd, 0, lights);
    memoryBarrier(cmd, shading_.writeStage(), shading_.writeAccess(), Stage::eCopy, Access::eTransferRead);
    const vk::BufferImageCopy region(0, 0, 0, vk::ImageSubresourceLayers(vk::ImageAspectFlagBits::eColor, 0, 0, 1),
                                     {0, 0, 0}, {t.width, t.height, 1});
    cmd.copyImageToBuffer(*shading_.shaded().image, vk::ImageLayout::eGeneral, *readBack.buffer, region);
    memoryBarrier(cmd, Stage::eCopy, Access::eTransferWrite, Stage::eHost, Access::eHostRead);
  });
  const auto* colors = static_cast<const uint8_t*>(readBack.mapped);
  for (size_t i = 0; i < pixels; ++i) std::memcpy(&shaded.pixels[3 * i], &colors[4 * i], 3);
}

DoubtfulPixels FrameLoop::readBack(Rendering& r) const {
  const GBufferTargets& t = gbuffer_.targets();
  const size_t pixels = size_t(t.width) * t.height;
  const auto usage = vk::BufferUsageFlagBits::eTransferDst;
  const Buffer position = context_.createBuffer(pixels * 16, usage, Memory::HostVisible);
  const Buffer normal = context_.createBuffer(pixels * 16, usage, Memory::HostVisible);
  const Buffer triangle = context_.createBuffer(pixels * 4, usage, Memory::HostVisible);
  const Buffer mask = context_.createBuffer(pixels * t.lightCount, usage, Memory::HostVisible);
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
    const vk::BufferImageCopy layers(0, 0, 0,
                                     vk::ImageSubresourceLayers(vk::ImageAspectFlagBits::eColor, 0, 0, t.lightCount),
                                     {0, 0, 0}, {t.width, t.height, 1});
    cmd.copyImageToBuffer(*t.mask.image, vk::ImageLayout::eGeneral, *mask.buffer, layers);
    cmd.copyImageToBuffer(*shading_.shaded().image, vk::ImageLayout::eGeneral, *shaded.buffer, region);
    memoryBarrier(cmd, Stage::eCopy, Access::eTransferWrite, Stage::eHost, Access::eHostRead);
  });

  GBuffer& g = r.gbuffer;
  g.width = t.width;
  g.height = t.height;
  g.position.resize(pixels);
  g.normal.resize(pixels);
  g.triangle.resize(pixels);
  r.shaded = sombra::Image(t.width, t.height, 3);
  const auto* positions = static_cast<const glm::vec4*>(position.mapped);
  const auto* normals = static_cast<const glm::vec4*>(normal.mapped);
  const auto* masks = static_cast<const uint8_t*>(mask.mapped);
  const auto* colors = static_cast<const uint8_t*>(shaded.mapped);
  std::memcpy(g.triangle.data(), triangle.mapped, pixels * sizeof(uint32_t));
  for (size_t i = 0; i < pixels; ++i) {
    // The images are undefined on the background (GBufferTargets); the G-buffer is 0 there.
    const bool hit = g.triangle[i] != GBuffer::kNoHit;
    g.position[i] = hit ? scene_.frame().toWorld(glm::vec3(positions[i])) : glm::vec3(0.0f);
    g.normal[i] = hit ? glm::vec3(normals[i]) : glm::vec3(0.0f);
    std::memcpy(&r.shaded.pixels[3 * i], &colors[4 * i], 3);
  }
  r.masks.assign(t.lightCount, std::vector<uint8_t>(pixels));
  DoubtfulPixels doubtful(t.lightCount);
  for (uint32_t light = 0; light < t.lightCount; ++light)
    for (size_t i = 0; i < pixels; ++i) {
      const MaskReading reading = readMaskByte(masks[light * pixels + i]);
      r.masks[light][i] = reading == MaskReading::Shadow ? 0 : 1;
      if (reading == MaskReading::Doubt) doubtful[light].push_back(uint32_t(i));
    }
  return doubtful;
}

// The pixels of each light that the method left in doubt, decided by the scene's exact referee:
// their 0 or 1 goes into r.masks, r.redecidedPixels counts them, and a frame with any is shaded
// again so that r.shaded shows the final masks.
void redecide(FrameLoop& loop, SceneResources& scene, const FrameView& world, const DoubtfulPixels& doubtful,
              Rendering& r) {
  r.redecidedPixels.assign(doubtful.size(), 0);
  bool any = false;
  for (uint32_t light = 0; light < doubtful.size(); ++light) {
    if (doubtful[light].empty()) continue;
    const RefereeMasks decided = scene.referee().decidePixels(world.camera, r.gbuffer.width, r.gbuffer.height,
                                                              world.lights[light], r.gbuffer.triangle, doubtful[light]);
    for (size_t k = 0; k < doubtful[light].size(); ++k) r.masks[light][doubtful[light][k]] = decided.mask[k];
    r.redecidedPixels[light] = doubtful[light].size();
    any = true;
  }
  if (any) loop.reshade(world, r.masks, r.shaded);
}

void checkSize(uint32_t width, uint32_t height) {
  if (width == 0 || height == 0) throw std::invalid_argument("the image must have at least one pixel");
}

}  // namespace

struct Renderer::State {
  explicit State(const DeviceOptions& options) : context(options) {}
  explicit State(const ExternalDevice& device) : context(device) {}

  // The resources of `scene`, kept while its content stays the same (and by sessions using them).
  std::shared_ptr<SceneResources> resources(const Scene& scene) {
    if (!cached || cached->fingerprint() != SceneResources::fingerprint(scene)) {
      cached.reset();
      cached = std::make_shared<SceneResources>(context, scene);
    }
    return cached;
  }

  Context context;
  std::shared_ptr<SceneResources> cached;
};

struct Session::Impl {
  const Context& context;
  std::shared_ptr<SceneResources> scene;
  // The renderer's cached resources (Renderer::State::cached), which may be `scene`.
  std::shared_ptr<SceneResources>& cache;
  MethodOptions options;
  uint32_t width, height;
  std::unique_ptr<FrameLoop> loop;
  uint32_t frame = 0;
  std::optional<double> updateMs;  // the last updatePositions(), for the next frame's stage kUpdate
  std::optional<double> setUpMs;   // its part setting the method up again, for stage kUpdateSetUp

  void remake(uint32_t lightCount) {
    loop.reset();
    loop = std::make_unique<FrameLoop>(context, *scene, width, height, lightCount, options);
  }
};

Session::Session(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
Session::Session(Session&&) noexcept = default;
Session& Session::operator=(Session&&) noexcept = default;
Session::~Session() = default;

uint32_t Session::width() const { return impl_->width; }
uint32_t Session::height() const { return impl_->height; }

void Session::resize(uint32_t width, uint32_t height) {
  checkSize(width, height);
  if (width == impl_->width && height == impl_->height) return;
  const uint32_t lights = impl_->loop->lightCount();
  impl_->width = width;
  impl_->height = height;
  impl_->remake(lights);
}

double Session::updatePositions(std::span<const glm::vec3> positions) {
  const Timer update;
  Impl& s = *impl_;
  SceneResources::checkPositions(positions, s.scene->scene().positions.size());
  const uint32_t lights = s.loop->lightCount();
  s.loop->finish();
  // Resources another session uses are not moved under it: this session takes its own.
  const bool cached = s.cache == s.scene;
  const bool shared = s.scene.use_count() > (cached ? 2 : 1);
  if (cached && !shared) s.cache.reset();
  if (!shared) {
    s.setUpMs = s.loop->updatePositions(positions);
  } else {
    const Timer setUp;
    Scene moved;
    moved.positions.assign(positions.begin(), positions.end());
    moved.triangles = s.scene->scene().triangles;
    moved.meshes = s.scene->scene().meshes;
    auto fresh = std::make_shared<SceneResources>(s.context, moved);
    s.loop.reset();
    s.scene = std::move(fresh);
    s.remake(lights);
    s.setUpMs = setUp.milliseconds();
  }
  s.updateMs = update.milliseconds();
  return *s.updateMs;
}

Rendering Session::render(const FrameView& view) { return render(view, nullptr); }

Rendering Session::render(const FrameView& view, const GBuffer& gbuffer) { return render(view, &gbuffer); }

Rendering Session::render(const FrameView& view, const GBuffer* given) {
  validateLights(view.lights);
  if (given) impl_->loop->checkGivenGBuffer(*given);
  if (view.lights.size() != impl_->loop->lightCount()) impl_->remake(uint32_t(view.lights.size()));
  FrameLoop& loop = *impl_->loop;
  const uint32_t frame = impl_->frame++;
  loop.submit(view, frame, given);
  loop.finish();
  Rendering r;
  r.stageMs = loop.frameStageMs(frame);
  if (impl_->updateMs) r.stageMs[stage::kUpdate] = *impl_->updateMs;
  if (impl_->setUpMs) r.stageMs[stage::kUpdateSetUp] = *impl_->setUpMs;
  impl_->updateMs.reset();
  impl_->setUpMs.reset();
  loop.forget(frame);
  r.memoryBytes = loop.memoryBytes(impl_->options.method);
  redecide(loop, *impl_->scene, view, loop.readBack(r), r);
  return r;
}

void Session::record(VkCommandBuffer cmd, const FrameView& view, const RecordTargets& targets) {
  if (cmd == VK_NULL_HANDLE) throw std::invalid_argument("Session::record needs a command buffer");
  if (targets.depth != VK_NULL_HANDLE)
    throw UnsupportedError(fmt::format(
        "method {} cannot decide at the host's depth image: it decides at sombra's G-buffer samples (a world "
        "position on its own triangle's plane, the triangle's ID; the stencil methods count at sombra's depth), "
        "which a depth value does not give exactly; leave RecordTargets::depth null for sombra's own G-buffer",
        methodName(impl_->options.method)));
  validateLights(view.lights);
  if (view.lights.size() != impl_->loop->lightCount()) impl_->remake(uint32_t(view.lights.size()));
  impl_->loop->record(vk::CommandBuffer(cmd), view, targets);
}

MaskImage Session::mask() const {
  const Image& mask = impl_->loop->maskImage();
  MaskImage m;
  m.image = *mask.image;
  m.view = *mask.view;
  m.format = VkFormat(mask.format);
  m.width = impl_->width;
  m.height = impl_->height;
  m.layers = mask.layers;
  return m;
}

ShadedImage Session::shaded() const {
  const Image& shaded = impl_->loop->shadedImage();
  ShadedImage s;
  s.image = *shaded.image;
  s.view = *shaded.view;
  s.format = VkFormat(shaded.format);
  s.width = impl_->width;
  s.height = impl_->height;
  return s;
}

uint32_t Session::framesInFlight() { return kFramesInFlight; }

Renderer::Renderer(const DeviceOptions& options) : state_(std::make_unique<State>(options)) {}
Renderer::Renderer(const ExternalDevice& device) : state_(std::make_unique<State>(device)) {}
Renderer::~Renderer() = default;

const std::string& Renderer::deviceName() const { return state_->context.name(); }

std::string Renderer::driverName() const {
  const auto chain = state_->context.physicalDevice()
                         .getProperties2<vk::PhysicalDeviceProperties2, vk::PhysicalDeviceDriverProperties>();
  const auto& driver = chain.get<vk::PhysicalDeviceDriverProperties>();
  return fmt::format("{} {}", driver.driverName.data(), driver.driverInfo.data());
}
uint64_t Renderer::validationErrors() const { return state_->context.validationErrors(); }
const std::vector<std::string>& Renderer::validationMessages() const { return state_->context.validationMessages(); }

DeviceStatistics Renderer::deviceStatistics() const {
  const Context& context = state_->context;
  DeviceStatistics s;
  s.memoryBlocks = context.memoryPool().blockCount();
  s.memoryBlockBytes = context.memoryPool().blockBytes();
  s.pipelinesCreated = context.pipelinesCreated();
  s.pipelineCacheHits = context.pipelineCacheHits();
  s.pipelinesShared = context.pipelinesShared();
  s.pipelineCacheFile = context.pipelineCache().file().string();
  s.pipelineCacheLoaded = context.pipelineCache().loaded();
  return s;
}

std::vector<DeviceFeature> Renderer::missingFeatures(const MethodTraits& method) const {
  return gpu::missingFeatures(state_->context, method);
}

std::string Renderer::oftsCoverage(LightGridOptions::Coverage choice) const {
  return oftsCoverageName(gpu::oftsCoverage(state_->context, choice));
}

Rendering Renderer::render(const Scene& scene, uint32_t width, uint32_t height, const MethodOptions& options) {
  return render(scene, width, height, options, FrameView{scene.camera, {scene.light}});
}

Rendering Renderer::render(const Scene& scene, uint32_t width, uint32_t height, const MethodOptions& options,
                           const FrameView& view) {
  checkSize(width, height);
  if (options.measuredFrames == 0) throw std::invalid_argument("at least one measured frame is needed");
  validateLights(view.lights);
  SceneResources& resources = *state_->resources(scene);
  FrameLoop loop(state_->context, resources, width, height, uint32_t(view.lights.size()), options);
  for (uint32_t frame = 0; frame < options.warmupFrames; ++frame) loop.submit(view, StageTimer::kWarmup);
  for (uint32_t frame = 0; frame < options.measuredFrames; ++frame) loop.submit(view, 0);
  loop.finish();
  Rendering r;
  r.stageMs = loop.frameStageMs(0);
  r.memoryBytes = loop.memoryBytes(options.method);
  redecide(loop, resources, view, loop.readBack(r), r);
  return r;
}

PathTimes Renderer::renderPath(const Scene& scene, uint32_t width, uint32_t height, const MethodOptions& options,
                               const std::vector<FrameView>& frames, uint32_t repeat, const Progress& progress) {
  checkSize(width, height);
  if (frames.empty()) throw std::invalid_argument("a camera path needs at least one frame");
  if (repeat == 0) throw std::invalid_argument("every frame must be rendered at least once");
  for (const FrameView& frame : frames) {
    validateLights(frame.lights);
    if (frame.lights.size() != frames.front().lights.size())
      throw std::invalid_argument(fmt::format("frames of a path have {} and {} lights", frames.front().lights.size(),
                                              frame.lights.size()));
  }
  FrameLoop loop(state_->context, *state_->resources(scene), width, height, uint32_t(frames.front().lights.size()),
                 options, true);
  const uint32_t total = options.warmupFrames + uint32_t(frames.size()) * repeat;
  uint32_t done = 0;
  for (uint32_t frame = 0; frame < options.warmupFrames; ++frame) {
    loop.submit(frames.front(), StageTimer::kWarmup);
    if (progress) progress(++done, total);
  }
  for (uint32_t frame = 0; frame < frames.size(); ++frame)
    for (uint32_t r = 0; r < repeat; ++r) {
      loop.submit(frames[frame], frame);
      if (progress) progress(++done, total);
    }
  loop.finish();
  PathTimes times;
  for (uint32_t frame = 0; frame < frames.size(); ++frame) {
    times.frameStageMs.push_back(loop.frameStageMs(frame));
    times.frameCounts.push_back(loop.frameCounts(frame));
  }
  times.memoryBytes = loop.memoryBytes(options.method);
  return times;
}

Session Renderer::open(const Scene& scene, uint32_t width, uint32_t height, const MethodOptions& options) {
  checkSize(width, height);
  auto impl = std::unique_ptr<Session::Impl>(
      new Session::Impl{state_->context, state_->resources(scene), state_->cached, options, width, height, nullptr, 0, {}, {}});
  impl->remake(1);
  return Session(std::move(impl));
}

}  // namespace sombra::gpu
