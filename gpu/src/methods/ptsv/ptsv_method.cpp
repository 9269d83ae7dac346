#include "methods/ptsv/ptsv_method.hpp"

#include <algorithm>
#include <array>
#include <iterator>
#include <cmath>
#include <optional>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "closed_part_rules.hpp"
#include "compute_stage.hpp"
#include "shaders.hpp"
#include "sombra/gpu/stages.hpp"
#include "sombra/util/check.hpp"
#include "sombra/util/error.hpp"
#include "light_constants.hpp"
#include "methods/ptsv/ptsv_constants.h"
#include "texel_image_rows.hpp"
#include "texel_table_image.hpp"
#include "triangle_image.hpp"
#include "view_samples/view_sample_clusters.hpp"
#include "view_samples/view_sample_hierarchy.hpp"
#include "view_samples/view_sample_key_hierarchy.hpp"
#include "work_counters/work_counters.hpp"

namespace sombra::gpu {
namespace {

// ptsv_frustum_image.glslh: kTexelsPerFrustum texels of 16 bytes per triangle in rows of
// kFrustumImageWidth (texel_image_rows.hpp).
uint64_t frustumTexels(uint64_t triangles) { return glsl::kTexelsPerFrustum * triangles; }
uint64_t frustumImageRows(uint64_t triangles) {
  return texelImageRows(frustumTexels(triangles), glsl::kFrustumImageWidth);
}
uint64_t frustumImageBytes(uint64_t triangles) {
  return texelImageBytes(frustumTexels(triangles), glsl::kFrustumImageWidth);
}
// Pairs per queue (MethodOptions::ptsvQueuePairs = 0): on the scenes measured, enough for every
// level; an invocation that finds its queue full traverses the subtree alone, depth first, with a
// stack of at most kMaxLevels cells.
constexpr uint64_t kPairsPerTriangle = 16;
constexpr uint64_t kMinPairs = 1 << 18;
constexpr uint32_t kMaxLevels = glsl::kPtsvMaxLevels;
constexpr uint64_t kPairBytes = 8;
// queued[2], padding, then the indirect dispatch.
constexpr vk::DeviceSize kControlBytes = 32;
constexpr vk::DeviceSize kDispatchArgsOffset = 16;
// cptsv's auto memory reduction: dense cluster slots up to this many bytes.
constexpr uint64_t kDenseClusterLimit = uint64_t(256) << 20;
constexpr uint64_t kMiB = uint64_t(1) << 20;
// cptsv's depth slices, in widths of a level-1 cell: finer ones split curved and grazing surfaces
// into clusters of a few samples, which cost more to classify than they save.
constexpr uint32_t kSliceDepthInCells = 4;
// The Morton-keyed hierarchy's, as deep as a tile is wide: there a cluster is a node like any other,
// tested in bulk with the other children of its parent, and slices as deep as wide keep each level's
// nodes compact in depth (Sponza at 1920x1080: 35 % fewer sample decisions than 4 widths deep).
constexpr uint32_t kKeySliceDepthInCells = 1;

using Constants = glsl::PtsvConstants;

// cptsv's work counter of the boxes that the wedge test culled (ptsv_common.glslh's sum
// 2 topLevel + 3), "cptsv_wedge_culls".
constexpr const char* kWedgeCulls = "wedge_culls";

// Words of the doubt bits, one per sample, after the marks.
uint32_t doubtWords(const std::vector<HierarchyLevel>& levels) { return (levels[0].size.x * levels[0].size.y + 31) / 32; }

uint64_t queuePairs(uint64_t triangles) { return kPairsPerTriangle * triangles + kMinPairs; }

// What a method allocates, decided before anything is: the bytes of each part and the cluster
// layout (cptsv).
struct MemoryPlan {
  std::string method;
  uint64_t pairs = 0;  // per queue
  uint64_t hierarchy = 0, levels = 0, frusta = 0, queues = 0, marks = 0;  // levels: of hierarchy, the table
  uint64_t triangleCount = 0, triangleImage = 0;  // triangleImage: bytes
  uint64_t boxes = 0;  // of the hierarchy
  uint32_t topLevel = 0;
  uint64_t slotImageRows = 0;  // of the Morton-keyed hierarchy's build
  std::optional<ClusterLayout> clusters;
  uint64_t total() const {
    return hierarchy + frusta + queues + marks + triangleImage + (clusters ? clusters->bytes() : 0);
  }
};

// `keyed`: of the Morton-keyed hierarchy, whose build's buffers count as the hierarchy's.
MemoryPlan memoryPlan(const std::string& method, const std::vector<HierarchyLevel>& levels, bool keyed,
                      uint64_t triangles, uint64_t pairs, std::optional<bool> pooled, uint64_t poolClusters) {
  MemoryPlan plan;
  plan.method = method;
  plan.pairs = pairs;
  plan.topLevel = uint32_t(levels.size()) - 1;
  plan.levels = levels.size() * sizeof(HierarchyLevel);
  plan.boxes = hierarchyBoxCount(levels);
  plan.hierarchy = plan.levels + hierarchyBoxImageBytes(plan.boxes) + (keyed ? keyHierarchyBuildBytes(levels) : 0);
  if (keyed) plan.slotImageRows = keySlotImageRows(levels);
  plan.frusta = frustumImageBytes(triangles);
  plan.queues = 2 * kPairBytes * pairs + kControlBytes;
  plan.marks = (uint64_t(hierarchyMarkWords(levels)) + doubtWords(levels)) * sizeof(uint32_t);
  plan.triangleCount = triangles;
  plan.triangleImage = triangleImageBytes(triangles);
  if (pooled) plan.clusters = clusterLayout(levels, *pooled, poolClusters);
  return plan;
}

// The first problem of `plan` on this device or under `budgetMiB` (0: none), "" if it has none.
std::string planProblem(const MemoryPlan& plan, const Context& context, uint64_t budgetMiB) {
  const vk::PhysicalDeviceMemoryProperties memory = context.physicalDevice().getMemoryProperties();
  uint64_t heap = 0;
  for (uint32_t i = 0; i < memory.memoryHeapCount; ++i)
    if (memory.memoryHeaps[i].flags & vk::MemoryHeapFlagBits::eDeviceLocal)
      heap = std::max<uint64_t>(heap, memory.memoryHeaps[i].size);
  const uint64_t range = context.physicalDevice().getProperties().limits.maxStorageBufferRange;
  const uint64_t clusterBytes = plan.clusters ? plan.clusters->capacity * kClusterBytes : 0;
  const std::string parts =
      fmt::format("{} bytes: {} for the view-sample hierarchy, {} for the frusta, {} for the queues, {} for the marks, "
                  "{} for the triangle image{}",
                  plan.total(), plan.hierarchy, plan.frusta, plan.queues, plan.marks, plan.triangleImage,
                  plan.clusters ? fmt::format(", {} for the {} depth clusters", plan.clusters->bytes(),
                                              plan.clusters->pooled ? "pooled" : "dense")
                                : "");
  if (budgetMiB > 0 && plan.total() > budgetMiB * kMiB)
    return fmt::format("{} needs {}, over the budget of {} MiB", plan.method, parts, budgetMiB);
  if (heap > 0 && plan.total() > heap)
    return fmt::format("{} needs {}, over the device's {} bytes of device-local memory", plan.method, parts, heap);
  const uint64_t side = context.physicalDevice().getProperties().limits.maxImageDimension2D;
  if (hierarchyBoxImageRows(plan.boxes) > side)
    return fmt::format("{} needs an image of {} rows for the {} boxes of its view-sample hierarchy, over the "
                       "device's maxImageDimension2D of {} (a larger ptsv-branching needs fewer)",
                       plan.method, hierarchyBoxImageRows(plan.boxes), plan.boxes, side);
  if (plan.slotImageRows > side)
    return fmt::format("{} needs an image of {} rows for the cluster slots of its Morton-keyed hierarchy, over the "
                       "device's maxImageDimension2D of {}",
                       plan.method, plan.slotImageRows, side);
  const std::string triangleImage = triangleImageProblem(context, plan.triangleCount);
  if (!triangleImage.empty()) return fmt::format("{}: {}", plan.method, triangleImage);
  if (frustumImageRows(plan.triangleCount) > side)
    return fmt::format("{} needs a frustum image of {} rows for {} triangles, over the device's maxImageDimension2D "
                       "of {}",
                       plan.method, frustumImageRows(plan.triangleCount), plan.triangleCount, side);
  if (clusterBytes > range)
    return fmt::format("{} needs {} bytes in one buffer for its depth clusters, over the device's "
                       "maxStorageBufferRange of {} bytes",
                       plan.method, clusterBytes, range);
  return "";
}

// The plan for `setup`: for cptsv (`clustered`) on the tile hierarchy with the cluster layout that
// options.viewSamples.memoryReduction asks for, on the Morton-keyed one (`keyed`) without those
// clusters. Throws OptionError(MemoryBudget, ...) naming the bytes it would need when that is
// over the budget or the device's limits.
MemoryPlan checkedPlan(const MethodSetup& setup, bool clustered, bool keyed, uint32_t branching) {
  const GBufferTargets& t = setup.gbuffer.targets();
  const std::vector<HierarchyLevel> levels =
      keyed ? keyHierarchyLevels(t.width, t.height, branching) : hierarchyLevels(t.width, t.height, branching);
  const uint64_t triangles = setup.scene.triangleCount();
  const uint64_t range = setup.context.physicalDevice().getProperties().limits.maxStorageBufferRange;
  const TestHooks& hooks = setup.options.testHooks;
  const uint64_t wanted = hooks.ptsvQueuePairs > 0 ? hooks.ptsvQueuePairs : queuePairs(triangles);
  const uint64_t pairs = std::min<uint64_t>(wanted, range / (2 * kPairBytes));
  using Reduction = ViewSampleOptions::MemoryReduction;
  const Reduction reduction = setup.options.viewSamples.memoryReduction;
  std::optional<bool> pooled;
  if (clustered && !keyed) pooled = reduction == Reduction::On;
  // The pool within one buffer's reach: past it, cells only lose their clusters.
  const uint64_t poolClusters =
      hooks.cptsvPoolClusters > 0
          ? hooks.cptsvPoolClusters
          : std::min<uint64_t>(clusterLayout(levels, true).capacity, range / kClusterBytes);
  MemoryPlan plan = memoryPlan(clustered ? "cptsv" : "ptsv", levels, keyed, triangles, pairs, pooled, poolClusters);
  if (pooled && reduction == Reduction::Auto &&
      (plan.clusters->capacity * kClusterBytes > kDenseClusterLimit ||
       !planProblem(plan, setup.context, setup.options.memoryBudgetMiB).empty()))
    plan = memoryPlan("cptsv", levels, false, triangles, pairs, true, poolClusters);
  const std::string problem = planProblem(plan, setup.context, setup.options.memoryBudgetMiB);
  if (!problem.empty())
    throw OptionError(MethodOption::MemoryBudget, fmt::format("{} at {}x{}{}", problem, t.width, t.height,
                                                              plan.clusters && !plan.clusters->pooled
                                                                  ? " (cptsv-memory-reduction on needs less)"
                                                                  : ""));
  return plan;
}

// ptsv, and with depth clusters under the level-1 cells and the wedge test cptsv: the same frusta,
// traversal and resolve, the clusters only shortcutting the level-1 decisions and the wedges
// culling boxes that every sample of would be found outside anyway.
// The work counters' names in ptsv_common.glslh's order, prefixed "ptsv_" or "cptsv_".
std::vector<std::string> counterNames(bool clustered, uint32_t topLevel) {
  const std::string method = clustered ? "cptsv_" : "ptsv_";
  std::vector<std::string> names = {method + count::kSampleTests};
  for (uint32_t level = 1; level <= topLevel; ++level)
    names.push_back(fmt::format("{}{}_level{}", method, count::kCellTests, level));
  for (uint32_t level = 1; level <= topLevel; ++level)
    names.push_back(fmt::format("{}{}_level{}", method, count::kCellsSettled, level));
  names.push_back(method + count::kClusterTests);
  names.push_back(method + count::kClustersSettled);
  if (clustered) names.push_back(method + kWedgeCulls);
  return names;
}

class FrustumTraversalMethod final : public ShadowMethod {
 public:
  FrustumTraversalMethod(const MethodSetup& setup, bool clustered)
      : context_(setup.context), scene_(setup.scene), gbuffer_(setup.gbuffer),
        branching_(setup.options.viewSamples.branching), clustered_(clustered),
        keyed_(clustered && setup.options.viewSamples.hierarchy == ViewSampleOptions::Hierarchy::Morton),
        plan_(checkedPlan(setup, clustered, keyed_, branching_)),
        closedParts_(setup.context, setup.scene, setup.options.viewSamples.closedParts),
        counters_(setup.context, setup.options.workCounters, counterNames(clustered, plan_.topLevel), {}) {
    SOMBRA_CHECK_LT(plan_.topLevel, kMaxLevels);
    using Usage = vk::BufferUsageFlagBits;
    const uint32_t triangles = scene_.triangleCount();
    if (keyed_) keyHierarchy_.emplace(context_, gbuffer_, branching_, scene_.coordinateScale());
    else
      tileHierarchy_.emplace(context_, gbuffer_, branching_, scene_.coordinateScale());
    if (plan_.clusters) clusters_.emplace(context_, gbuffer_, *tileHierarchy_, *plan_.clusters, scene_.coordinateScale());
    placeholder_ = context_.createBuffer(16, Usage::eStorageBuffer, Memory::DeviceLocal, "ptsv placeholder");
    frusta_ = createTexelTable(context_, frustumTexels(triangles), glsl::kFrustumImageWidth);
    triangleImage_ = createTriangleImage(context_, triangles);
    // Both queues in one buffer, within maxStorageBufferRange (checkedPlan()).
    capacity_ = uint32_t(plan_.pairs);
    queue_ = context_.createBuffer(2 * kPairBytes * capacity_, Usage::eStorageBuffer, Memory::DeviceLocal,
                                   "ptsv queues");
    control_ = context_.createBuffer(kControlBytes, Usage::eStorageBuffer | Usage::eIndirectBuffer | Usage::eTransferDst,
                                     Memory::DeviceLocal, "ptsv control");
    marks_ = context_.createBuffer(vk::DeviceSize(hierarchyMarkWords(levels()) + doubtWords(levels())) * sizeof(uint32_t),
                                   Usage::eStorageBuffer | Usage::eTransferDst, Memory::DeviceLocal, "ptsv marks");
    constants_.topLevel = plan_.topLevel;
    constants_.triangleCount = triangles;
    constants_.capacity = capacity_;
    constants_.branching = branching_;
    constants_.doubtOffset = hierarchyMarkWords(levels());
    constants_.scale = scene_.coordinateScale();
    createPipelines();
  }

  void record(const FrameInputs& frame) override {
    using Stage = vk::PipelineStageFlagBits2;
    using Access = vk::AccessFlagBits2;
    const vk::CommandBuffer cmd = frame.cmd;
    // One hierarchy serves all lights of the frame.
    if (frame.lightIndex == 0) {
      if (keyHierarchy_) keyHierarchy_->record(cmd, frame.view, slicing(frame.view));
      else
        tileHierarchy_->record(cmd);
      if (clusters_) clusters_->record(cmd, frame.view, slicing(frame.view));
      frame.mark(stage::kHierarchy);
    }
    // The previous light's passes are done with the marks, queues and counters.
    memoryBarrier(cmd, Stage::eComputeShader | Stage::eDrawIndirect,
                  Access::eShaderStorageRead | Access::eShaderStorageWrite | Access::eIndirectCommandRead,
                  Stage::eTransfer, Access::eTransferWrite);
    cmd.fillBuffer(*marks_.buffer, 0, VK_WHOLE_SIZE, 0);
    cmd.fillBuffer(*control_.buffer, 0, VK_WHOLE_SIZE, 0);
    if (frame.lightIndex == 0) counters_.recordSlot(cmd, frame.slot);
    memoryBarrier(cmd, Stage::eTransfer, Access::eTransferWrite, Stage::eComputeShader,
                  Access::eShaderStorageRead | Access::eShaderStorageWrite);
    // The previous light's traversal is done with the triangle and frustum images; the frusta pass
    // writes every texel it reads anew (the sides and frusta follow the light).
    for (const Image* image : {&triangleImage_, &frusta_})
      imageBarrier(cmd, *image->image, vk::ImageAspectFlagBits::eColor, vk::ImageLayout::eUndefined,
                   vk::ImageLayout::eGeneral, Stage::eComputeShader, Access::eShaderStorageRead, Stage::eComputeShader,
                   Access::eShaderStorageWrite);
    closedParts_.record(cmd, frame.worldLight, Stage::eComputeShader);
    Constants constants = constants_;
    constants.light = lightConstants(scene_, frame.light, frame.worldLight);
    constants.maskLayer = frame.lightIndex;
    cmd.bindDescriptorSets(vk::PipelineBindPoint::eCompute, *bindings_.layout, 0, *bindings_.set, {});
    const auto run = [&](const SharedPipeline& pipeline) {
      cmd.bindPipeline(vk::PipelineBindPoint::eCompute, *pipeline);
      cmd.pushConstants<Constants>(*bindings_.layout, vk::ShaderStageFlagBits::eCompute, 0, constants);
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
    counters_.recordHostRead(cmd);
  }

  // Every per-frame structure is built from the positions buffer, moved in place; the scale is the
  // only constant that follows the scene (the memory plan follows the triangle count).
  bool updatesOnMove() const override { return true; }
  bool positionsMoved() override {
    constants_.scale = scene_.coordinateScale();
    if (keyHierarchy_) keyHierarchy_->setScale(constants_.scale);
    else
      tileHierarchy_->setScale(constants_.scale);
    if (clusters_) clusters_->setScale(constants_.scale);
    closedParts_.positionsMoved();
    return true;
  }

  void addWorkCounts(uint32_t slot, std::map<std::string, double>& counts) const override {
    counters_.addCounts(slot, counts);
  }

  uint64_t memoryBytes() const override {
    return (keyHierarchy_ ? keyHierarchy_->memoryBytes() : tileHierarchy_->memoryBytes()) + frusta_.bytes +
           triangleImage_.bytes + queue_.size + control_.size + marks_.size +
           (clusters_ ? clusters_->memoryBytes() : 0) + placeholder_.size + closedParts_.memoryBytes() +
           counters_.memoryBytes();
  }

 private:
  const std::vector<HierarchyLevel>& levels() const {
    return keyHierarchy_ ? keyHierarchy_->levels() : tileHierarchy_->levels();
  }

  // Slices from the near plane to the farthest the scene's cube can be, kSliceDepthInCells times
  // as deep as a level-1 cell is wide (its longer side), kKeySliceDepthInCells for the keyed hierarchy.
  DepthSlicing slicing(const ViewConstants& view) const {
    const float near = view.viewProjection[3][2];
    const float far = glm::length(glm::vec3(view.origin)) + std::sqrt(3.0f) * scene_.coordinateScale();
    const glm::uvec2 tile = levels()[1].tile;
    return depthSlicing(near, std::max(far, 2.0f * near), 2.0f * std::atan(view.right.w), gbuffer_.targets().height,
                        (keyed_ ? kKeySliceDepthInCells : kSliceDepthInCells) * std::max(tile.x, tile.y));
  }

  void createPipelines() {
    const GBufferTargets& t = gbuffer_.targets();
    // The shaders never read the clusters of the hierarchy they do not walk (kClusteredLeaves,
    // kKeyedHierarchy false): a placeholder fills their bindings.
    const Buffer& cellClusters = clusters_ ? clusters_->cellClusters() : placeholder_;
    const Buffer& clusters = clusters_ ? clusters_->clusters() : placeholder_;
    const Buffer& keyClusters = keyHierarchy_ ? keyHierarchy_->sortedClusters() : placeholder_;
    const Buffer& places = keyHierarchy_ ? keyHierarchy_->places() : placeholder_;
    // ptsv and cptsv on tiles bind the G-buffer's triangle image there (r32ui too), never read.
    const vk::ImageView pixelSlots = keyHierarchy_ ? keyHierarchy_->pixelSlots() : *t.triangle.view;
    const Buffer& levelBuffer = keyHierarchy_ ? keyHierarchy_->levelBuffer() : tileHierarchy_->levelBuffer();
    const vk::ImageView boxes = keyHierarchy_ ? keyHierarchy_->boxes() : tileHierarchy_->boxes();
    bindings_ = computeBindings(context_,
                                {*t.position.view, *t.triangle.view, *t.mask.view, &scene_.positions(), &scene_.triangles(),
                                 &levelBuffer, boxes, &marks_, *frusta_.view, &queue_, &control_, &cellClusters,
                                 &clusters, &counters_.buffer(), *triangleImage_.view, &keyClusters, pixelSlots, &places,
                                 &closedParts_.partOf(), &closedParts_.rules()},
                                sizeof(Constants));
    // Specialisation constants 0 to 3: kClusteredLeaves, kCountWork, kWedgeCulling and
    // kKeyedHierarchy (ptsv_common.glslh); cptsv culls with the wedges, ptsv does not.
    const auto flag = [](bool b) { return b ? VK_TRUE : VK_FALSE; };
    const std::array<vk::Bool32, 4> values = {flag(clusters_.has_value()), flag(counters_.counting()),
                                              flag(clustered_), flag(keyed_)};
    const std::array<vk::SpecializationMapEntry, 4> entries = {
        vk::SpecializationMapEntry(0, 0, sizeof(vk::Bool32)), vk::SpecializationMapEntry(1, 4, sizeof(vk::Bool32)),
        vk::SpecializationMapEntry(2, 8, sizeof(vk::Bool32)), vk::SpecializationMapEntry(3, 12, sizeof(vk::Bool32))};
    const vk::SpecializationInfo specialization(4, entries.data(), sizeof(values), values.data());
    frustaPipeline_ = bindings_.pipeline(context_, shader_ptsv_frusta_comp(), &specialization);
    argsPipeline_ = bindings_.pipeline(context_, shader_ptsv_queue_args_comp(), &specialization);
    traversePipeline_ = bindings_.pipeline(context_, shader_ptsv_traverse_comp(), &specialization);
    resolvePipeline_ = bindings_.pipeline(context_, shader_ptsv_resolve_comp(), &specialization);
  }

  const Context& context_;
  const SceneResources& scene_;
  const GBufferPass& gbuffer_;
  uint32_t branching_;
  bool clustered_;
  bool keyed_;
  MemoryPlan plan_;
  ClosedPartRules closedParts_;
  WorkCounters counters_;
  std::optional<ViewSampleHierarchy> tileHierarchy_;
  std::optional<ViewSampleKeyHierarchy> keyHierarchy_;
  std::optional<ViewSampleClusters> clusters_;
  Buffer placeholder_;
  uint32_t capacity_ = 0;
  Constants constants_{};
  Image frusta_;
  Image triangleImage_;
  Buffer queue_;
  Buffer control_;
  Buffer marks_;
  ComputeBindings bindings_;
  SharedPipeline frustaPipeline_{nullptr};
  SharedPipeline argsPipeline_{nullptr};
  SharedPipeline traversePipeline_{nullptr};
  SharedPipeline resolvePipeline_{nullptr};
};

}  // namespace

std::unique_ptr<ShadowMethod> createPtsvMethod(const MethodSetup& setup) {
  return std::make_unique<FrustumTraversalMethod>(setup, false);
}

std::unique_ptr<ShadowMethod> createCptsvMethod(const MethodSetup& setup) {
  return std::make_unique<FrustumTraversalMethod>(setup, true);
}

uint64_t ptsvMemoryEstimate(const WorkloadSize& size) {
  // At most pixels / 7 cells above the samples (B >= 8), a mark bit for every sample and cell and
  // a doubt bit for every sample;
  // boxes of one and a half 16-byte texels, two per level-1 cell: at most pixels / 3; the triangle
  // image and the closed parts.
  const uint64_t pixels = uint64_t(size.width) * size.height;
  const uint64_t cells = pixels / 7 + 1;
  return frustumImageBytes(size.triangles) + 2 * kPairBytes * queuePairs(size.triangles) + kControlBytes +
         hierarchyBoxImageBytes(pixels / 3 + 2) + (2 * pixels + cells) / 8 + 4 + triangleImageBytes(size.triangles) +
         ClosedPartRules::memoryEstimate(size.triangles);
}

uint64_t cptsvMemoryEstimate(const WorkloadSize& size) {
  // ptsv's, and the clusters as auto lays them out at B = 32: 8 + 32 * 48 bytes per cell of 32
  // samples, pooled (8 + 4 * 48) above the dense limit.
  const uint64_t pixels = uint64_t(size.width) * size.height;
  const uint64_t dense = pixels / 32 * (8 + 32 * kClusterBytes);
  return ptsvMemoryEstimate(size) + (dense > kDenseClusterLimit ? pixels / 32 * (8 + 4 * kClusterBytes) : dense);
}

}  // namespace sombra::gpu
