#include "methods/dpsv/dpsv_method.hpp"

#include <algorithm>
#include <array>
#include <bit>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "closed_part_rules.hpp"
#include "compute_stage.hpp"
#include "shaders.hpp"
#include "sombra/gpu/stages.hpp"
#include "sombra/util/error.hpp"
#include "light_constants.hpp"
#include "renderer_hooks.hpp"
#include "texel_image_rows.hpp"
#include "texel_table_image.hpp"
#include "work_counters/work_counters.hpp"
#include "methods/dpsv/dpsv_constants.h"
#include "methods/dpsv/dpsv_tree_layout.h"

namespace sombra::gpu {
namespace {

// dpsv_tree_layout.h: a TreeTriangle and a BuildState per triangle and for the root, and the
// crossings per triangle.
constexpr uint64_t kRecordBytes = sizeof(glsl::TreeTriangle);
constexpr uint64_t kBuildStateBytes = sizeof(glsl::BuildState);
constexpr uint64_t kCrossingBytes = sizeof(glsl::uint) * glsl::kCrossingsPerTriangle;
constexpr uint64_t kMiB = uint64_t(1) << 20;
// dpsv_traverse.comp.glsl's kStackSize per traversal: the paper's hybrid keeps a short stack; the
// stack traversal (the default: with hybrid the fastest on lavapipe, within noise of each other,
// docs/history/PERFORMANCE-2026-12.md) one that the scenes measured never fill.
constexpr int kHybridStack = 8;
constexpr int kFullStack = 64;

using Constants = glsl::DpsvConstants;

uint64_t treeBytes(uint64_t triangles) { return kRecordBytes * (triangles + 1); }
uint64_t buildStateBytes(uint64_t triangles) { return kBuildStateBytes * (triangles + 1); }
uint64_t crossingBytes(uint64_t triangles) { return kCrossingBytes * (triangles + 1); }
// dpsv_rounds.glslh: a RoundList per listed round and one for the last dispatch's first round, then
// two lists of triangle indices.
uint64_t roundsBytes(uint64_t triangles) {
  return sizeof(glsl::RoundList) * (glsl::kListedRounds + 1) + 2 * sizeof(glsl::uint) * triangles;
}
// dpsv_nodes.glslh: the traversal's copy of the tree, kTexelsPerNode texels of 16 bytes per node,
// in rows of kNodeImageWidth (texel_image_rows.hpp), so that memoryEstimate() is what lavapipe
// allocates.
uint64_t nodeImageTexels(uint64_t triangles) { return glsl::kNodesPerRecord * triangles * glsl::kTexelsPerNode; }
uint64_t nodeImageRows(uint64_t triangles) { return texelImageRows(nodeImageTexels(triangles), glsl::kNodeImageWidth); }
uint64_t nodeImageBytes(uint64_t triangles) { return texelImageBytes(nodeImageTexels(triangles), glsl::kNodeImageWidth); }
// dpsv_traverse.comp.glsl's Careful: a count and a VkDispatchIndirectCommand, then a pixel per sample.
constexpr uint64_t kCarefulHeaderBytes = 4 * sizeof(glsl::uint);
uint64_t carefulBytes(uint64_t pixels) { return kCarefulHeaderBytes + sizeof(glsl::uint) * pixels; }
uint64_t totalBytes(uint64_t triangles, uint64_t pixels) {
  return treeBytes(triangles) + buildStateBytes(triangles) + roundsBytes(triangles) + crossingBytes(triangles) +
         nodeImageBytes(triangles) + carefulBytes(pixels) + ClosedPartRules::memoryEstimate(triangles);
}

// A device address as GL_EXT_buffer_reference_uvec2 takes it: low word, high word.
glm::uvec2 addressWords(vk::DeviceAddress address) { return glm::uvec2(uint32_t(address), uint32_t(address >> 32)); }

int stackSize(DpsvOptions::Traversal traversal) {
  switch (traversal) {
    case DpsvOptions::Traversal::Hybrid: return kHybridStack;
    case DpsvOptions::Traversal::Stack: return kFullStack;
    case DpsvOptions::Traversal::Stackless: return 0;
  }
  throw std::logic_error("unknown dpsv traversal");
}

// Throws OptionError(MemoryBudget, ...) where the tree does not fit.
uint64_t checkedTreeBytes(const MethodSetup& setup) {
  const uint64_t triangles = setup.scene.triangleCount();
  const uint64_t bytes = treeBytes(triangles);
  const GBufferTargets& targets = setup.gbuffer.targets();
  const uint64_t pixels = uint64_t(targets.width) * targets.height;
  const uint64_t total = totalBytes(triangles, pixels);
  const vk::PhysicalDeviceMemoryProperties memory = setup.context.physicalDevice().getMemoryProperties();
  uint64_t heap = 0;
  for (uint32_t i = 0; i < memory.memoryHeapCount; ++i)
    if (memory.memoryHeaps[i].flags & vk::MemoryHeapFlagBits::eDeviceLocal)
      heap = std::max<uint64_t>(heap, memory.memoryHeaps[i].size);
  const uint64_t range = setup.context.physicalDevice().getProperties().limits.maxStorageBufferRange;
  const uint64_t budget = setup.options.memoryBudgetMiB;
  const std::string need =
      fmt::format("dpsv needs {} bytes: {} for the TOP tree of {} triangles, {} for its build, {} for its crossing "
                  "ranges, {} for the traversal's copy, {} for the list of samples the float filter leaves",
                  total, bytes, triangles, buildStateBytes(triangles) + roundsBytes(triangles), crossingBytes(triangles),
                  nodeImageBytes(triangles), carefulBytes(pixels));
  if (budget > 0 && total > budget * kMiB)
    throw OptionError(MethodOption::MemoryBudget, fmt::format("{}, over the budget of {} MiB", need, budget));
  if (heap > 0 && total > heap)
    throw OptionError(MethodOption::MemoryBudget,
                      fmt::format("{}, over the device's {} bytes of device-local memory", need, heap));
  if (bytes > range || buildStateBytes(triangles) > range || roundsBytes(triangles) > range)
    throw OptionError(MethodOption::MemoryBudget,
                      fmt::format("{}, the tree (or its build state) in one buffer over the device's "
                                  "maxStorageBufferRange of {} bytes",
                                  need, range));
  const uint64_t side = setup.context.physicalDevice().getProperties().limits.maxImageDimension2D;
  if (nodeImageRows(triangles) > side)
    throw OptionError(MethodOption::MemoryBudget,
                      fmt::format("{}, the traversal's copy an image of {} rows over the device's maxImageDimension2D "
                                  "of {}",
                                  need, nodeImageRows(triangles), side));
  return bytes;
}

// The most work groups of an indirect dispatch (the build's rounds, the careful pass), whose
// invocations then stride over their list: maxComputeWorkGroupCount[0], or fewer where the
// environment's SOMBRA_DPSV_MAX_GROUPS says (gpu_dpsv_test makes them stride with it).
uint32_t maxGroups(const Context& context) {
  return uint32_t(limitFromEnvironment("SOMBRA_DPSV_MAX_GROUPS",
                                       context.physicalDevice().getProperties().limits.maxComputeWorkGroupCount[0]));
}

// The build's listed rounds: none for a small scene, else kListedRounds, or fewer where the
// environment's SOMBRA_DPSV_LISTED_ROUNDS says (gpu_dpsv_test hands the rounds to the last
// dispatch early with it, as a scene of more rounds than kListedRounds does).
uint32_t listedRounds(uint32_t triangles) {
  if (triangles < glsl::kListedMinTriangles) return 0;
  return uint32_t(limitFromEnvironment("SOMBRA_DPSV_LISTED_ROUNDS", glsl::kListedRounds));
}

// The build's phases (dpsv_insert.glslh): round 0 lists the keys below kPhaseFirstKeys (or fewer
// where the environment's SOMBRA_DPSV_PHASE_KEYS says: gpu_dpsv_test makes a small scene's build
// take several phases with it), each later phase kPhaseGrowth times as many keys kPhaseRounds rounds
// after the one before, at the latest in the last dispatch's first round; a small scene lists every
// key in round 0. An early round settles few triangles (as many as there are slots asked for): a
// triangle listed later leaves out the walks it would lose there (on the dragon 1.8 M walks
// against 14.4 M). The last phase enters in round 24, below kListedRounds, so that the rounds do
// not grow (docs/PERFORMANCE.md).
constexpr uint64_t kPhaseFirstKeys = 4096;
constexpr uint64_t kPhaseGrowth = 4;
constexpr uint32_t kPhaseRounds = 6;

struct Phase {
  uint32_t round;
  uint32_t keysEnd;  // its keys from the previous phase's end
};

std::vector<Phase> buildPhases(uint32_t indexBits, uint32_t listedRounds) {
  const uint64_t keys = uint64_t(1) << indexBits;
  uint64_t end =
      listedRounds == 0 ? keys : std::min(limitFromEnvironment("SOMBRA_DPSV_PHASE_KEYS", kPhaseFirstKeys), keys);
  std::vector<Phase> phases = {{0, uint32_t(end)}};
  for (uint32_t j = 1; end < keys; ++j) {
    end = std::min(end * kPhaseGrowth, keys);
    const uint32_t round = std::min(j * kPhaseRounds, listedRounds);
    if (phases.back().round == round)
      phases.back().keysEnd = uint32_t(end);
    else
      phases.push_back({round, uint32_t(end)});
  }
  return phases;
}

class DpsvMethod final : public ShadowMethod {
 public:
  explicit DpsvMethod(const MethodSetup& setup)
      : context_(setup.context), scene_(setup.scene), gbuffer_(setup.gbuffer),
        stackSize_(stackSize(setup.options.dpsv.traversal)), coherent_(setup.options.dpsv.coherent),
        counters_(setup.context, setup.options.workCounters, {count::kDpsvSamples, count::kDpsvNodes},
                  {count::kDpsvNodes}),
        closedParts_(setup.context, setup.scene, setup.options.dpsv.closedParts) {
    const uint64_t bytes = checkedTreeBytes(setup);
    // The build reads the frusta and the corners by device address (dpsv_insert.glslh).
    tree_ = context_.createBuffer(
        bytes, vk::BufferUsageFlagBits::eStorageBuffer | vk::BufferUsageFlagBits::eShaderDeviceAddress,
        Memory::DeviceLocal, "dpsv tree");
    build_ = context_.createBuffer(buildStateBytes(scene_.triangleCount()), vk::BufferUsageFlagBits::eStorageBuffer,
                                   Memory::DeviceLocal, "dpsv build state");
    rounds_ = context_.createBuffer(roundsBytes(scene_.triangleCount()),
                                    vk::BufferUsageFlagBits::eStorageBuffer | vk::BufferUsageFlagBits::eIndirectBuffer |
                                        vk::BufferUsageFlagBits::eTransferDst,
                                    Memory::DeviceLocal, "dpsv build rounds");
    crossings_ = context_.createBuffer(crossingBytes(scene_.triangleCount()), vk::BufferUsageFlagBits::eStorageBuffer,
                                       Memory::DeviceLocal, "dpsv crossing ranges");
    nodes_ = createTexelTable(context_, nodeImageTexels(scene_.triangleCount()), glsl::kNodeImageWidth);
    const GBufferTargets& t = gbuffer_.targets();
    // Only the two passes list samples; the other traversals bind the list's header alone.
    careful_ = context_.createBuffer(carefulBytes(filtered() ? uint64_t(t.width) * t.height : 0),
                                     vk::BufferUsageFlagBits::eStorageBuffer | vk::BufferUsageFlagBits::eIndirectBuffer |
                                         vk::BufferUsageFlagBits::eTransferDst,
                                     Memory::DeviceLocal, "dpsv careful samples");
    constants_.size = glm::uvec2(t.width, t.height);
    constants_.triangleCount = scene_.triangleCount();
    constants_.scale = scene_.coordinateScale();
    constants_.indexBits = std::max(1, int(std::bit_width(constants_.triangleCount)));
    constants_.maxGroups = maxGroups(context_);
    constants_.treeAddress = addressWords(tree_.address);
    constants_.positionsAddress = addressWords(scene_.positions().address);
    constants_.indicesAddress = addressWords(scene_.triangles().address);
    constants_.listedRounds = listedRounds(constants_.triangleCount);
    phases_ = buildPhases(constants_.indexBits, constants_.listedRounds);
    constants_.keys = glm::uvec2(0, phases_.front().keysEnd);
    createPipelines();
  }

  void record(const FrameInputs& frame) override {
    using Stage = vk::PipelineStageFlagBits2;
    using Access = vk::AccessFlagBits2;
    const vk::CommandBuffer cmd = frame.cmd;
    const auto computeToCompute = [&] {
      memoryBarrier(cmd, Stage::eComputeShader, Access::eShaderStorageWrite | Access::eShaderStorageRead,
                    Stage::eComputeShader, Access::eShaderStorageRead | Access::eShaderStorageWrite);
    };
    Constants constants = constants_;
    constants.light = lightConstants(scene_, frame.light, frame.worldLight);
    constants.maskLayer = frame.lightIndex;
    if (frame.lightIndex == 0) counters_.recordSlot(cmd, frame.slot);
    // lightDepth() is |w x - xyz| of the scaled light for a point light: below |xyz| + w sqrt(3)
    // scale over the scene's cube; its rounding a few ulps of the largest depth, for bounds and
    // samples alike.
    const glm::vec4& l = constants.light.light;
    const double reach = glm::length(glm::dvec3(glm::vec3(l)));
    const double unit = l.w != 0.0f ? double(l.w) : 1.0;
    constants.depthMargin = float(64.0 * std::numeric_limits<float>::epsilon() * (8.0 * unit * constants.scale + reach));
    cmd.bindDescriptorSets(vk::PipelineBindPoint::eCompute, *bindings_.layout, 0, *bindings_.set, {});
    const auto run = [&](const SharedPipeline& pipeline) {
      cmd.bindPipeline(vk::PipelineBindPoint::eCompute, *pipeline);
      cmd.pushConstants<Constants>(*bindings_.layout, vk::ShaderStageFlagBits::eCompute, 0, constants);
    };
    const uint32_t triangleGroups = (constants.triangleCount + 64) / 64;  // and the root's record
    // The previous light's build is done with the round lists.
    memoryBarrier(cmd, Stage::eDrawIndirect | Stage::eComputeShader,
                  Access::eIndirectCommandRead | Access::eShaderStorageRead, Stage::eTransfer, Access::eTransferWrite);
    cmd.fillBuffer(*rounds_.buffer, 0, sizeof(glsl::RoundList) * (glsl::kListedRounds + 1), 0);
    memoryBarrier(cmd, Stage::eTransfer, Access::eTransferWrite, Stage::eComputeShader,
                  Access::eShaderStorageRead | Access::eShaderStorageWrite);
    // The previous light's traversal is done with the tree.
    computeToCompute();
    closedParts_.record(cmd, frame.worldLight, Stage::eComputeShader);
    run(frustaPipeline_);
    ComputeStage::dispatchRows(cmd, triangleGroups);
    frame.mark(stage::kFrusta);
    const auto roundToRound = [&] {
      memoryBarrier(cmd, Stage::eComputeShader, Access::eShaderStorageWrite,
                    Stage::eDrawIndirect | Stage::eComputeShader,
                    Access::eIndirectCommandRead | Access::eShaderStorageRead | Access::eShaderStorageWrite);
    };
    // The build: a dispatch per listed round, as many work groups as its list needs, then one work
    // group for the rounds left, over the lists too (dpsv_build.comp.glsl); before the round of a
    // later phase, a dispatch over its keys lists its triangles (dpsv_phase.comp.glsl).
    auto phase = phases_.begin() + 1;
    for (uint32_t round = 0; round <= constants.listedRounds; ++round) {
      constants.round = round;
      if (phase != phases_.end() && phase->round == round) {
        constants.keys = glm::uvec2(phase[-1].keysEnd, phase->keysEnd);
        roundToRound();
        run(phasePipeline_);
        ComputeStage::dispatchRows(cmd, (constants.keys.y - constants.keys.x + 63) / 64);
        ++phase;
      }
      roundToRound();
      run(buildPipeline_);
      if (round < constants.listedRounds)
        cmd.dispatchIndirect(*rounds_.buffer, sizeof(glsl::RoundList) * round + sizeof(glsl::uint));
      else
        cmd.dispatch(1, 1, 1);
    }
    computeToCompute();
    run(depthsPipeline_);
    ComputeStage::dispatchRows(cmd, triangleGroups);
    // Every texel the traversal reads is written anew (the previous light's traversal is done).
    computeToCompute();
    imageBarrier(cmd, *nodes_.image, vk::ImageAspectFlagBits::eColor, vk::ImageLayout::eUndefined,
                 vk::ImageLayout::eGeneral, Stage::eComputeShader, Access::eShaderStorageRead, Stage::eComputeShader,
                 Access::eShaderStorageWrite);
    run(nodesPipeline_);
    ComputeStage::dispatchRows(cmd, (glsl::kNodesPerRecord * constants.triangleCount + 63) / 64);
    frame.mark(stage::kTreeBuild);
    computeToCompute();
    const uint32_t tilesX = (constants.size.x + 7) / 8, tilesY = (constants.size.y + 7) / 8;
    if (filtered()) {
      // The previous light's careful pass is done with the list.
      memoryBarrier(cmd, Stage::eDrawIndirect | Stage::eComputeShader, Access::eIndirectCommandRead | Access::eShaderStorageRead,
                    Stage::eTransfer, Access::eTransferWrite);
      cmd.fillBuffer(*careful_.buffer, 0, kCarefulHeaderBytes, 0);
      memoryBarrier(cmd, Stage::eTransfer, Access::eTransferWrite, Stage::eComputeShader,
                    Access::eShaderStorageRead | Access::eShaderStorageWrite);
      run(filterPipeline_);
      cmd.dispatch(tilesX, tilesY, 1);
      frame.mark(stage::kTraversal);
      memoryBarrier(cmd, Stage::eComputeShader, Access::eShaderStorageWrite, Stage::eDrawIndirect | Stage::eComputeShader,
                    Access::eIndirectCommandRead | Access::eShaderStorageRead);
      run(traversePipeline_);
      cmd.dispatchIndirect(*careful_.buffer, sizeof(glsl::uint));
      frame.mark(stage::kCarefulTraversal);
    } else {
      run(traversePipeline_);
      cmd.dispatch(tilesX, tilesY, 1);
      frame.mark(stage::kTraversal);
    }
    counters_.recordHostRead(cmd);
  }

  void addWorkCounts(uint32_t slot, std::map<std::string, double>& counts) const override {
    if (!counters_.counting()) return;
    counters_.addCounts(slot, counts);
    const uint64_t samples = counters_.sum(slot, 0);
    counts[count::kDpsvNodesPerSample] += samples > 0 ? double(counters_.sum(slot, 1)) / double(samples) : 0.0;
  }

  uint64_t memoryBytes() const override {
    return tree_.size + build_.size + rounds_.size + crossings_.size + nodes_.bytes + careful_.size +
           closedParts_.memoryBytes() + counters_.memoryBytes();
  }

  // The tree is built from the positions in every frame: only the coordinate scale moves. Moved
  // parts may intersect themselves: from then on every triangle stays.
  bool updatesOnMove() const override { return true; }
  bool positionsMoved() override {
    constants_.scale = scene_.coordinateScale();
    closedParts_.positionsMoved();
    return true;
  }

 private:
  // The stack traversal decides in two passes: the float filter over every sample, then the careful
  // traversal over the samples it leaves (dpsv_traverse.comp.glsl's kPass).
  bool filtered() const { return stackSize_ == kFullStack && !coherent_; }

  void createPipelines() {
    const GBufferTargets& t = gbuffer_.targets();
    bindings_ = computeBindings(context_,
                                {*t.position.view, *t.triangle.view, *t.mask.view, &scene_.positions(), &scene_.triangles(),
                                 &tree_, &build_, &crossings_, &counters_.buffer(), *nodes_.view, &careful_, &rounds_,
                                 &closedParts_.partOf(), &closedParts_.rules()},
                                sizeof(Constants));
    frustaPipeline_ = bindings_.pipeline(context_, shader_dpsv_frusta_comp());
    phasePipeline_ = bindings_.pipeline(context_, shader_dpsv_phase_comp());
    buildPipeline_ = bindings_.pipeline(context_, shader_dpsv_build_comp());
    depthsPipeline_ = bindings_.pipeline(context_, shader_dpsv_depths_comp());
    nodesPipeline_ = bindings_.pipeline(context_, shader_dpsv_nodes_comp());
    if (filtered()) {
      filterPipeline_ = traversePipeline(kFilterPass);
      traversePipeline_ = traversePipeline(kCarefulPass);
    } else
      traversePipeline_ = traversePipeline(kEverySample);
  }

  // dpsv_traverse.comp.glsl's kPass.
  static constexpr int32_t kEverySample = 0, kFilterPass = 1, kCarefulPass = 2;

  SharedPipeline traversePipeline(int32_t pass) const {
    // Specialisation constants 0 to 3: the traversal's kStackSize, kCoherent, kCountWork and kPass
    // (dpsv_traverse.comp.glsl).
    const std::array<int32_t, 4> values = {stackSize_, int32_t(coherent_ ? VK_TRUE : VK_FALSE),
                                           int32_t(counters_.counting() ? VK_TRUE : VK_FALSE), pass};
    const std::array<vk::SpecializationMapEntry, 4> entries = {
        vk::SpecializationMapEntry(0, 0, sizeof(int32_t)), vk::SpecializationMapEntry(1, sizeof(int32_t), sizeof(VkBool32)),
        vk::SpecializationMapEntry(2, 2 * sizeof(int32_t), sizeof(VkBool32)),
        vk::SpecializationMapEntry(3, 3 * sizeof(int32_t), sizeof(int32_t))};
    const vk::SpecializationInfo specialization(uint32_t(entries.size()), entries.data(), sizeof(values), values.data());
    return bindings_.pipeline(context_, shader_dpsv_traverse_comp(), &specialization);
  }

  const Context& context_;
  const SceneResources& scene_;
  const GBufferPass& gbuffer_;
  int stackSize_;
  bool coherent_;
  WorkCounters counters_;
  ClosedPartRules closedParts_;
  Constants constants_{};
  std::vector<Phase> phases_;
  Buffer tree_;
  Buffer build_;
  Buffer rounds_;
  Buffer crossings_;
  Image nodes_;
  Buffer careful_;
  ComputeBindings bindings_;
  SharedPipeline frustaPipeline_{nullptr};
  SharedPipeline phasePipeline_{nullptr};
  SharedPipeline buildPipeline_{nullptr};
  SharedPipeline depthsPipeline_{nullptr};
  SharedPipeline nodesPipeline_{nullptr};
  SharedPipeline filterPipeline_{nullptr};
  SharedPipeline traversePipeline_{nullptr};
};

}  // namespace

std::unique_ptr<ShadowMethod> createDpsvMethod(const MethodSetup& setup) { return std::make_unique<DpsvMethod>(setup); }

uint64_t dpsvMemoryEstimate(const WorkloadSize& size) {
  return totalBytes(size.triangles, uint64_t(size.width) * size.height);
}

}  // namespace sombra::gpu
