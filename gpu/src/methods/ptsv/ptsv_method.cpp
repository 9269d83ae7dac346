#include "methods/ptsv/ptsv_method.hpp"

#include <algorithm>
#include <array>
#include <iterator>
#include <limits>

#include <fmt/format.h>

#include "compute_stage.hpp"
#include "shaders.hpp"
#include "sombra/gpu/stages.hpp"
#include "sombra/util/check.hpp"
#include "sombra/util/error.hpp"
#include "triangle_planes.hpp"
#include "view_samples/view_sample_hierarchy.hpp"

namespace sombra::gpu {
namespace {

// The reference's contact tolerances (shadow_tracer.cpp), in ulps of the scene scale, as rt's.
constexpr float kRoundingUlps = 4.0f;
constexpr float kCoplanarUlps = 64.0f;
// Per triangle: its plane, its frustum (ptsv_common.glslh: six vec4).
constexpr uint64_t kPlaneBytes = 16;
constexpr uint64_t kFrustumBytes = 96;
// Pairs per queue (MethodOptions::ptsvQueuePairs = 0): on the scenes measured, enough for every
// level; an invocation that finds its queue full traverses the subtree alone, depth first, with a
// stack of at most kMaxLevels cells.
constexpr uint64_t kPairsPerTriangle = 16;
constexpr uint64_t kMinPairs = 1 << 18;
constexpr uint32_t kMaxLevels = 24;  // ptsv_traverse.comp.glsl: kMaxDepth
constexpr uint64_t kPairBytes = 8;
// queued[2], padding, then the indirect dispatch.
constexpr vk::DeviceSize kControlBytes = 32;
constexpr vk::DeviceSize kDispatchArgsOffset = 16;

struct Constants {
  glm::vec4 light;
  uint32_t level;
  uint32_t topLevel;
  uint32_t triangleCount;
  uint32_t capacity;
  uint32_t inQueue;
  uint32_t branching;
  uint32_t maskLayer;
  float roundingTolerance;
  float coplanarTolerance;
  float scale;
};

uint64_t queuePairs(uint64_t triangles) { return kPairsPerTriangle * triangles + kMinPairs; }

uint32_t checkedBranching(uint32_t branching) {
  if (std::find(std::begin(kBranchingFactors), std::end(kBranchingFactors), branching) == std::end(kBranchingFactors))
    throw InputError("--ptsv-branching", fmt::format("branching factor {} is not one of 8, 16, 32, 64", branching));
  return branching;
}

class PtsvMethod final : public ShadowMethod {
 public:
  explicit PtsvMethod(const MethodSetup& setup)
      : context_(setup.context), scene_(setup.scene), gbuffer_(setup.gbuffer),
        branching_(checkedBranching(setup.options.ptsvBranching)),
        hierarchy_(setup.context, setup.gbuffer, branching_) {
    SOMBRA_CHECK_LT(hierarchy_.topLevel(), kMaxLevels);
    using Usage = vk::BufferUsageFlagBits;
    const uint32_t triangles = scene_.triangleCount();
    planes_ = uploadTrianglePlanes(context_, scene_.scene());
    frusta_ = context_.createBuffer(std::max<uint64_t>(triangles, 1) * kFrustumBytes, Usage::eStorageBuffer,
                                    Memory::DeviceLocal, "ptsv frusta");
    // Both queues in one buffer, within maxStorageBufferRange.
    const uint64_t range = context_.physicalDevice().getProperties().limits.maxStorageBufferRange;
    const uint64_t pairs = setup.options.ptsvQueuePairs > 0 ? setup.options.ptsvQueuePairs : queuePairs(triangles);
    capacity_ = uint32_t(std::min(pairs, range / (2 * kPairBytes)));
    queue_ = context_.createBuffer(2 * kPairBytes * capacity_, Usage::eStorageBuffer, Memory::DeviceLocal,
                                   "ptsv queues");
    control_ = context_.createBuffer(kControlBytes, Usage::eStorageBuffer | Usage::eIndirectBuffer | Usage::eTransferDst,
                                     Memory::DeviceLocal, "ptsv control");
    marks_ = context_.createBuffer(vk::DeviceSize(hierarchy_.markWords()) * sizeof(uint32_t),
                                   Usage::eStorageBuffer | Usage::eTransferDst, Memory::DeviceLocal, "ptsv marks");
    const float ulp = std::numeric_limits<float>::epsilon() * scene_.coordinateScale();
    constants_.topLevel = hierarchy_.topLevel();
    constants_.triangleCount = triangles;
    constants_.capacity = capacity_;
    constants_.branching = branching_;
    constants_.roundingTolerance = kRoundingUlps * ulp;
    constants_.coplanarTolerance = kCoplanarUlps * ulp;
    constants_.scale = scene_.coordinateScale();
    createPipelines();
  }

  void record(const FrameInputs& frame) override {
    using Stage = vk::PipelineStageFlagBits2;
    using Access = vk::AccessFlagBits2;
    const vk::CommandBuffer cmd = frame.cmd;
    // One hierarchy serves all lights of the frame.
    if (frame.lightIndex == 0) {
      hierarchy_.record(cmd);
      frame.mark(stage::kHierarchy);
    }
    // The previous light's passes are done with the marks, queues and counters.
    memoryBarrier(cmd, Stage::eComputeShader | Stage::eDrawIndirect,
                  Access::eShaderStorageRead | Access::eShaderStorageWrite | Access::eIndirectCommandRead,
                  Stage::eTransfer, Access::eTransferWrite);
    cmd.fillBuffer(*marks_.buffer, 0, VK_WHOLE_SIZE, 0);
    cmd.fillBuffer(*control_.buffer, 0, VK_WHOLE_SIZE, 0);
    memoryBarrier(cmd, Stage::eTransfer, Access::eTransferWrite, Stage::eComputeShader,
                  Access::eShaderStorageRead | Access::eShaderStorageWrite);
    Constants constants = constants_;
    constants.light = frame.light;
    constants.maskLayer = frame.lightIndex;
    cmd.bindDescriptorSets(vk::PipelineBindPoint::eCompute, *layout_, 0, *set_, {});
    const auto run = [&](const vk::raii::Pipeline& pipeline) {
      cmd.bindPipeline(vk::PipelineBindPoint::eCompute, *pipeline);
      cmd.pushConstants<Constants>(*layout_, vk::ShaderStageFlagBits::eCompute, 0, constants);
    };
    const auto computeToCompute = [&](Stage extraStage, Access extraAccess) {
      memoryBarrier(cmd, Stage::eComputeShader, Access::eShaderStorageWrite | Access::eShaderStorageRead,
                    Stage::eComputeShader | extraStage,
                    Access::eShaderStorageRead | Access::eShaderStorageWrite | extraAccess);
    };
    run(frustaPipeline_);
    ComputeStage::dispatchRows(cmd, (constants.triangleCount + 63) / 64);
    frame.mark(stage::kFrusta);
    for (uint32_t level = constants.topLevel; level >= 1; --level) {
      constants.level = level;
      constants.inQueue = (constants.topLevel - level) % 2;
      computeToCompute(Stage::eDrawIndirect, Access::eIndirectCommandRead);
      run(argsPipeline_);
      cmd.dispatch(1, 1, 1);
      computeToCompute(Stage::eDrawIndirect, Access::eIndirectCommandRead);
      run(traversePipeline_);
      cmd.dispatchIndirect(*control_.buffer, kDispatchArgsOffset);
    }
    frame.mark(stage::kTraversal);
    computeToCompute({}, {});
    run(resolvePipeline_);
    const GBufferTargets& t = gbuffer_.targets();
    cmd.dispatch((t.width + 7) / 8, (t.height + 7) / 8, 1);
    frame.mark(stage::kResolve);
  }

  uint64_t memoryBytes() const override {
    return hierarchy_.memoryBytes() + planes_.size + frusta_.size + queue_.size + control_.size + marks_.size;
  }

 private:
  void createPipelines() {
    const auto& device = context_.device();
    const auto compute = vk::ShaderStageFlagBits::eCompute;
    std::array<vk::DescriptorSetLayoutBinding, 12> bindings;
    for (uint32_t i = 0; i < bindings.size(); ++i)
      bindings[i] = vk::DescriptorSetLayoutBinding(
          i, i < 3 ? vk::DescriptorType::eStorageImage : vk::DescriptorType::eStorageBuffer, 1, compute);
    setLayout_ = vk::raii::DescriptorSetLayout(device, vk::DescriptorSetLayoutCreateInfo({}, bindings));
    const std::array poolSizes = {vk::DescriptorPoolSize(vk::DescriptorType::eStorageImage, 3),
                                  vk::DescriptorPoolSize(vk::DescriptorType::eStorageBuffer, 9)};
    pool_ = vk::raii::DescriptorPool(
        device, vk::DescriptorPoolCreateInfo(vk::DescriptorPoolCreateFlagBits::eFreeDescriptorSet, 1, poolSizes));
    set_ = std::move(vk::raii::DescriptorSets(device, vk::DescriptorSetAllocateInfo(*pool_, *setLayout_)).front());

    const GBufferTargets& t = gbuffer_.targets();
    const std::array images = {vk::DescriptorImageInfo({}, *t.position.view, vk::ImageLayout::eGeneral),
                               vk::DescriptorImageInfo({}, *t.triangle.view, vk::ImageLayout::eGeneral),
                               vk::DescriptorImageInfo({}, *t.mask.view, vk::ImageLayout::eGeneral)};
    const std::array<const Buffer*, 9> buffers = {&scene_.positions(),     &scene_.triangles(), &planes_,
                                                  &hierarchy_.levelBuffer(), &hierarchy_.boxes(), &marks_,
                                                  &frusta_,                &queue_,             &control_};
    std::array<vk::DescriptorBufferInfo, 9> bufferInfos;
    std::vector<vk::WriteDescriptorSet> writes;
    for (uint32_t i = 0; i < images.size(); ++i)
      writes.emplace_back(*set_, i, 0, vk::DescriptorType::eStorageImage, images[i]);
    for (uint32_t i = 0; i < buffers.size(); ++i) {
      bufferInfos[i] = vk::DescriptorBufferInfo(*buffers[i]->buffer, 0, VK_WHOLE_SIZE);
      writes.emplace_back(*set_, uint32_t(images.size()) + i, 0, vk::DescriptorType::eStorageBuffer, nullptr,
                          bufferInfos[i]);
    }
    device.updateDescriptorSets(writes, {});

    const vk::PushConstantRange push(compute, 0, sizeof(Constants));
    const vk::DescriptorSetLayout setLayout = *setLayout_;
    layout_ = vk::raii::PipelineLayout(device, vk::PipelineLayoutCreateInfo({}, setLayout, push));
    const auto pipeline = [&](const std::vector<uint32_t>& spirv) {
      const vk::raii::ShaderModule shader = context_.shaderModule(spirv);
      return vk::raii::Pipeline(
          device, nullptr,
          vk::ComputePipelineCreateInfo({}, vk::PipelineShaderStageCreateInfo({}, compute, *shader, "main"), *layout_));
    };
    frustaPipeline_ = pipeline(shader_ptsv_frusta_comp());
    argsPipeline_ = pipeline(shader_ptsv_queue_args_comp());
    traversePipeline_ = pipeline(shader_ptsv_traverse_comp());
    resolvePipeline_ = pipeline(shader_ptsv_resolve_comp());
  }

  const Context& context_;
  const SceneResources& scene_;
  const GBufferPass& gbuffer_;
  uint32_t branching_;
  ViewSampleHierarchy hierarchy_;
  uint32_t capacity_ = 0;
  Constants constants_{};
  Buffer planes_;
  Buffer frusta_;
  Buffer queue_;
  Buffer control_;
  Buffer marks_;
  vk::raii::DescriptorSetLayout setLayout_{nullptr};
  vk::raii::DescriptorPool pool_{nullptr};
  vk::raii::DescriptorSet set_{nullptr};
  vk::raii::PipelineLayout layout_{nullptr};
  vk::raii::Pipeline frustaPipeline_{nullptr};
  vk::raii::Pipeline argsPipeline_{nullptr};
  vk::raii::Pipeline traversePipeline_{nullptr};
  vk::raii::Pipeline resolvePipeline_{nullptr};
};

}  // namespace

std::unique_ptr<ShadowMethod> createPtsvMethod(const MethodSetup& setup) { return std::make_unique<PtsvMethod>(setup); }

uint64_t ptsvMemoryEstimate(const WorkloadSize& size) {
  // At most pixels / 7 cells above the samples (B >= 8), a mark bit for every sample and cell;
  // 32-byte boxes, two per level-1 cell: at most pixels / 3.
  const uint64_t pixels = uint64_t(size.width) * size.height;
  const uint64_t cells = pixels / 7 + 1;
  return (kPlaneBytes + kFrustumBytes) * size.triangles + 2 * kPairBytes * queuePairs(size.triangles) + kControlBytes +
         32 * (pixels / 3 + 2) + (pixels + cells) / 8;
}

}  // namespace sombra::gpu
