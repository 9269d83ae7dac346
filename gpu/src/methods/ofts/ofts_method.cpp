#include "methods/ofts/ofts_method.hpp"

#include <algorithm>
#include <array>
#include <bit>
#include <cstddef>
#include <optional>
#include <vector>

#include "closed_part_rules.hpp"
#include "compute_stage.hpp"
#include "light_grids/light_grid.hpp"
#include "methods/ofts/ofts_coverage.hpp"
#include "shaders.hpp"
#include "shadow_maps/shadow_map_layers.hpp"
#include "sombra/gpu/stages.hpp"
#include "light_sides.hpp"
#include "sombra/util/error.hpp"
#include "work_counters/work_counters.hpp"

namespace sombra::gpu {
namespace {

constexpr uint64_t kFaces = 6;
// Per layer (the faces' own, each reprojected rectangle's) and face: lowest texel x, y, then highest
// (ofts_common.glslh: Windows).
constexpr vk::DeviceSize kLayerWindowBytes = 4 * 4 * kFaces;
vk::DeviceSize windowBytes(uint32_t rectangles) { return kLayerWindowBytes * (1 + rectangles); }
// Per face the heat texels over the threshold (lowest x, y, then highest), then the faces holding
// samples, then with several rectangles each part's rectangle (ofts_common.glslh: Projections).
constexpr vk::DeviceSize kRectangleBytes = 4 * 4 * kFaces;
constexpr vk::DeviceSize kProjectionBytes = kRectangleBytes + 4;
vk::DeviceSize projectionBytes(uint32_t rectangles) {
  return kProjectionBytes + (rectangles > 1 ? rectangles * kRectangleBytes : 0);
}

// The parts per side of --ofts-reprojection-rectangles K (a square: the option's choices).
uint32_t splitOf(uint32_t rectangles) {
  uint32_t split = 1;
  while (split * split < rectangles) ++split;
  return split;
}

// The specialization constants of ofts_common.glslh.
struct OftsConstants {
  VkBool32 depthBound;
  uint32_t heatSize;
  uint32_t threshold;
  VkBool32 countWork;
  uint32_t tileCapacity;
  uint32_t split;
  uint32_t mostNodes;
};

uint64_t pixelsOf(const GBufferTargets& t) { return uint64_t(t.width) * t.height; }

// The pool (ofts_common.glslh: Pool): the nodes taken, then (sample, next link) per node.
constexpr vk::DeviceSize kPoolHeaderBytes = 8;
constexpr vk::DeviceSize kPoolNodeBytes = 8;

// The pool's nodes unless told otherwise: two per pixel (the anchor's frames take 0.09 per sample;
// the dragon's orbit frame at 640x360 0.34 per pixel, 27 per sample of its error boxes up to 16
// texels a side; Sponza's first 0.18).
uint64_t poolNodesFor(uint64_t pixels) { return 2 * pixels + 1; }

// The tile queue (ofts_common.glslh: Tiles): its indirect dispatch and count, then a uvec4 per
// tile of kTileSide x kTileSide texels. Unless told otherwise it holds every tile of every layer
// of every face once (a few large triangles cover most of a face).
constexpr vk::DeviceSize kTileHeaderBytes = 16;
constexpr vk::DeviceSize kTileBytes = 16;
constexpr uint64_t kTileSide = 16;
uint64_t tilesFor(uint32_t size, uint32_t layers) {
  const uint64_t side = (size + kTileSide - 1) / kTileSide;
  return kFaces * layers * side * side;
}

class OftsMethod final : public ShadowMethod {
 public:
  explicit OftsMethod(const MethodSetup& setup)
      : context_(setup.context), scene_(setup.scene), gbuffer_(setup.gbuffer),
        size_(checkedLightGridSize(setup.options.lightGrid.oftsSize, MethodOption::OftsSize)),
        depthBound_(setup.options.lightGrid.oftsDepthBound),
        heatSize_(checkedLightGridSize(setup.options.lightGrid.oftsHeatSize, MethodOption::OftsHeatSize)),
        threshold_(setup.options.lightGrid.oftsReprojectionThreshold),
        // Reprojected rectangles per face; without reprojection 1, whose buffers go unread.
        rectangles_(threshold_ > 0 ? setup.options.lightGrid.oftsReprojectionRectangles : 1),
        coverage_(oftsCoverage(setup.context, setup.options.lightGrid.oftsCoverage)),
        // The geometry and fragment stages only where they rasterize (a device may lack them).
        stages_(coverage_ == OftsCoverage::Compute ? vk::ShaderStageFlags(vk::ShaderStageFlagBits::eCompute)
                                                   : kOftsStages),
        culling_(setup.scene.scene(), ShadowMapKind::Cube, ShadowMapCulling::Frustum), sides_(setup.context, setup.scene),
        closedParts_(setup.context, setup.scene, setup.options.lightGrid.oftsClosedParts),
        counters_(setup.context, setup.options.workCounters && coverage_ == OftsCoverage::Compute,
                  {count::kOftsSamples, count::kOftsTriangleSampleTests, count::kOftsTexelVisits,
                   count::kOftsListLength, count::kOftsEveryTriangleSamples, count::kOftsPoolNodes,
                   count::kOftsPoolFullSamples, count::kOftsFaceCrossingSamples, count::kOftsWideBoxSamples},
                  {count::kOftsListLength}) {
    if (threshold_ > 0 && coverage_ != OftsCoverage::Compute)
      throw OptionError(MethodOption::OftsReprojectionThreshold,
                        "reprojection needs ofts-coverage compute (or auto): ofts-coverage raster has no reprojected "
                        "layer");
    using Usage = vk::BufferUsageFlagBits;
    const auto storage = Usage::eStorageBuffer | Usage::eTransferDst;
    const uint64_t pixels = pixelsOf(gbuffer_.targets());
    // A layer per face (with reprojection one more per rectangle); with the depth bound each
    // texel's head is followed by its farthest sample's depth (ofts_common.glslh: headTexel()).
    heads_ = context_.createImage((depthBound_ ? 2 : 1) * size_, size_, vk::Format::eR32Uint,
                                  vk::ImageUsageFlagBits::eStorage | vk::ImageUsageFlagBits::eTransferDst,
                                  vk::ImageAspectFlagBits::eColor, uint32_t(layers() * kFaces), true);
    const GBufferTargets& targets = gbuffer_.targets();
    next_ = context_.createImage(targets.width, targets.height, vk::Format::eR32Uint, vk::ImageUsageFlagBits::eStorage,
                                 vk::ImageAspectFlagBits::eColor);
    // Links from sampleCount() on name pool nodes: the pool ends below kEmpty.
    const uint64_t range = context_.physicalDevice().getProperties().limits.maxStorageBufferRange;
    const uint64_t wanted = setup.options.testHooks.oftsPoolNodes > 0 ? setup.options.testHooks.oftsPoolNodes
                                                                      : poolNodesFor(pixels);
    poolNodes_ = uint32_t(std::min<uint64_t>(
        {wanted, (range - kPoolHeaderBytes) / kPoolNodeBytes, uint64_t(0xfffffffeu) - pixels}));
    pool_ = context_.createBuffer(kPoolHeaderBytes + kPoolNodeBytes * poolNodes_, storage, Memory::DeviceLocal,
                                  "ofts list pool");
    // A shadow bit per sample, then a doubt bit per sample, 32 of a row a texel (ofts_common.glslh:
    // bitTexel()).
    shadowed_ = context_.createImage((targets.width + 31) / 32, targets.height, vk::Format::eR32Uint,
                                     vk::ImageUsageFlagBits::eStorage | vk::ImageUsageFlagBits::eTransferDst,
                                     vk::ImageAspectFlagBits::eColor, 2);
    windows_ = context_.createBuffer(windowBytes(rectangles_), storage, Memory::DeviceLocal, "ofts face windows");
    // Without reprojection the shaders never read them: one word each.
    heat_ = context_.createBuffer(threshold_ > 0 ? 4 * kFaces * heatSize_ * heatSize_ : 4, storage,
                                  Memory::DeviceLocal, "ofts heat map");
    projections_ = context_.createBuffer(projectionBytes(rectangles_), storage, Memory::DeviceLocal,
                                         "ofts reprojected rectangles");
    // The rasterization path queues no tiles.
    tileCapacity_ = coverage_ == OftsCoverage::Compute
                        ? uint32_t(std::min<uint64_t>(
                              {tilesFor(size_, layers()),
                               context_.physicalDevice().getProperties().limits.maxComputeWorkGroupCount[0],
                               (range - kTileHeaderBytes) / kTileBytes}))
                        : 0;
    tiles_ = context_.createBuffer(kTileHeaderBytes + kTileBytes * std::max<uint32_t>(tileCapacity_, 1),
                                   storage | Usage::eIndirectBuffer, Memory::DeviceLocal, "ofts tile queue");
    createPipelines();
  }

  void record(const FrameInputs& frame) override {
    using Stage = vk::PipelineStageFlagBits2;
    using Access = vk::AccessFlagBits2;
    const vk::CommandBuffer cmd = frame.cmd;
    LightGridFrame constants =
        lightGridFrame(scene_, lightConstants(scene_, frame.light, frame.worldLight), size_, frame.lightIndex);
    // The faces whose (widened) frusta meet the view's part of the scene; the orthographic face
    // always.
    if (constants.faceCount == 6)
      constants.faces = culling_
                            .cull(glm::vec3(constants.origin), basisAlong(glm::vec3(0.0f, -1.0f, 0.0f)), 1.0f,
                                  2.0f * constants.margin, frame.view)
                            .activeLayers;
    frame.counts[count::kOftsActiveFaces] += double(std::popcount(constants.faces));
    constants.capacity = poolNodes_;
    // The previous light's passes are done with the lists and bits.
    const auto rasterStages = Stage::eGeometryShader | Stage::eFragmentShader;
    const auto listStages = raster_ ? Stage::eComputeShader | rasterStages : Stage::eComputeShader;
    memoryBarrier(cmd, listStages, Access::eShaderStorageRead | Access::eShaderStorageWrite, Stage::eTransfer,
                  Access::eTransferWrite);
    const auto color = vk::ImageAspectFlagBits::eColor;
    imageBarrier(cmd, *heads_.image, color, vk::ImageLayout::eUndefined, vk::ImageLayout::eGeneral, listStages,
                 Access::eShaderStorageRead | Access::eShaderStorageWrite, Stage::eTransfer, Access::eTransferWrite);
    cmd.clearColorImage(*heads_.image, vk::ImageLayout::eGeneral,
                        vk::ClearColorValue(std::array<uint32_t, 4>{0xffffffffu, 0xffffffffu, 0xffffffffu, 0xffffffffu}),
                        vk::ImageSubresourceRange(color, 0, 1, 0, VK_REMAINING_ARRAY_LAYERS));
    // Every link the lists hold is written before it is read.
    imageBarrier(cmd, *next_.image, color, vk::ImageLayout::eUndefined, vk::ImageLayout::eGeneral, listStages,
                 Access::eShaderStorageRead | Access::eShaderStorageWrite, Stage::eComputeShader, Access::eShaderStorageWrite);
    imageBarrier(cmd, *shadowed_.image, color, vk::ImageLayout::eUndefined, vk::ImageLayout::eGeneral, listStages,
                 Access::eShaderStorageRead | Access::eShaderStorageWrite, Stage::eTransfer, Access::eTransferWrite);
    cmd.clearColorImage(*shadowed_.image, vk::ImageLayout::eGeneral,
                        vk::ClearColorValue(std::array<uint32_t, 4>{0u, 0u, 0u, 0u}),
                        vk::ImageSubresourceRange(color, 0, 1, 0, VK_REMAINING_ARRAY_LAYERS));
    cmd.fillBuffer(*pool_.buffer, 0, 4, 0);
    cmd.fillBuffer(*pool_.buffer, 4, 4, 0xffffffffu);
    // The tile pass's dispatch (0, 1, 1) and the tiles asked for (0).
    cmd.fillBuffer(*tiles_.buffer, 0, 4, 0);
    cmd.fillBuffer(*tiles_.buffer, 4, 8, 1);
    cmd.fillBuffer(*tiles_.buffer, 12, 4, 0);
    for (vk::DeviceSize layer = 0; layer < windows_.size; layer += kLayerWindowBytes) {
      cmd.fillBuffer(*windows_.buffer, layer, kLayerWindowBytes / 2, 0xffffffffu);
      cmd.fillBuffer(*windows_.buffer, layer + kLayerWindowBytes / 2, kLayerWindowBytes / 2, 0);
    }
    if (threshold_ > 0) {
      cmd.fillBuffer(*heat_.buffer, 0, VK_WHOLE_SIZE, 0);
      cmd.fillBuffer(*projections_.buffer, 0, kRectangleBytes / 2, 0xffffffffu);
      cmd.fillBuffer(*projections_.buffer, kRectangleBytes / 2, kProjectionBytes - kRectangleBytes / 2, 0);
      for (vk::DeviceSize part = kProjectionBytes; part < projections_.size; part += kRectangleBytes) {
        cmd.fillBuffer(*projections_.buffer, part, kRectangleBytes / 2, 0xffffffffu);
        cmd.fillBuffer(*projections_.buffer, part + kRectangleBytes / 2, kRectangleBytes / 2, 0);
      }
    }
    memoryBarrier(cmd, Stage::eTransfer, Access::eTransferWrite, Stage::eComputeShader,
                  Access::eShaderStorageRead | Access::eShaderStorageWrite);
    sides_.record(cmd, constants.light, listStages);
    closedParts_.record(cmd, frame.worldLight, listStages);
    if (frame.lightIndex == 0) counters_.recordSlot(cmd, frame.slot);
    frame.mark(stage::kOftsClear);
    const GBufferTargets& t = gbuffer_.targets();
    cmd.bindDescriptorSets(vk::PipelineBindPoint::eCompute, *bindings_.layout, 0, *bindings_.set, {});
    cmd.pushConstants<LightGridFrame>(*bindings_.layout, stages_, 0, constants);
    const auto computeToCompute = [&] {
      memoryBarrier(cmd, Stage::eComputeShader, Access::eShaderStorageWrite | Access::eShaderStorageRead,
                    Stage::eComputeShader, Access::eShaderStorageRead | Access::eShaderStorageWrite);
    };
    if (threshold_ > 0) {
      cmd.bindPipeline(vk::PipelineBindPoint::eCompute, *heatPipeline_);
      cmd.dispatch((t.width + 7) / 8, (t.height + 7) / 8, 1);
      frame.mark(stage::kOftsHeat);
      computeToCompute();
      cmd.bindPipeline(vk::PipelineBindPoint::eCompute, *projectionsPipeline_);
      cmd.dispatch((heatSize_ + 7) / 8, (heatSize_ + 7) / 8, constants.faceCount);
      if (rectangles_ > 1) {
        computeToCompute();
        cmd.bindPipeline(vk::PipelineBindPoint::eCompute, *partsPipeline_);
        cmd.dispatch((heatSize_ + 7) / 8, (heatSize_ + 7) / 8, constants.faceCount);
      }
      frame.mark(stage::kOftsProjections);
      computeToCompute();
    }
    cmd.bindPipeline(vk::PipelineBindPoint::eCompute, *samplesPipeline_);
    cmd.dispatch((t.width + 7) / 8, (t.height + 7) / 8, 1);
    frame.mark(stage::kOftsIzb);
    if (raster_) {
      memoryBarrier(cmd, Stage::eComputeShader, Access::eShaderStorageWrite, rasterStages,
                    Access::eShaderStorageRead | Access::eShaderStorageWrite);
      raster_->record(cmd, bindings_, constants);
      memoryBarrier(cmd, Stage::eFragmentShader, Access::eShaderStorageWrite, Stage::eComputeShader,
                    Access::eShaderStorageRead | Access::eShaderStorageWrite);
    } else {
      computeToCompute();
      cmd.bindPipeline(vk::PipelineBindPoint::eCompute, *traversePipeline_);
      ComputeStage::dispatchRows(cmd, (constants.triangleCount + 63) / 64);
      memoryBarrier(cmd, Stage::eComputeShader, Access::eShaderStorageWrite | Access::eShaderStorageRead,
                    Stage::eComputeShader | Stage::eDrawIndirect,
                    Access::eShaderStorageRead | Access::eShaderStorageWrite | Access::eIndirectCommandRead);
      cmd.bindPipeline(vk::PipelineBindPoint::eCompute, *tilesPipeline_);
      cmd.dispatchIndirect(*tiles_.buffer, 0);
      computeToCompute();
    }
    cmd.bindPipeline(vk::PipelineBindPoint::eCompute, *everyTrianglePipeline_);
    ComputeStage::dispatchRows(cmd, (constants.triangleCount + 63) / 64);
    frame.mark(stage::kOftsTraversal);
    computeToCompute();
    cmd.bindPipeline(vk::PipelineBindPoint::eCompute, *resolvePipeline_);
    cmd.dispatch((t.width + 7) / 8, (t.height + 7) / 8, 1);
    frame.mark(stage::kOftsResolve);
    counters_.recordHostRead(cmd);
  }

  void addWorkCounts(uint32_t slot, std::map<std::string, double>& counts) const override {
    if (!counters_.counting()) return;
    counters_.addCounts(slot, counts);
    const double samples = double(counters_.sum(slot, 0)), visits = double(counters_.sum(slot, 2));
    counts[count::kOftsTriangleSampleTestsPerSample] += samples > 0.0 ? double(counters_.sum(slot, 1)) / samples : 0.0;
    counts[count::kOftsListLengthMean] += visits > 0.0 ? double(counters_.sum(slot, 3)) / visits : 0.0;
  }

  // The lists and grids are built from the positions buffer, moved in place, in every frame, the
  // grids' frames from the scene's bounds as they are then: only the faces' culling spheres follow.
  bool updatesOnMove() const override { return true; }
  bool positionsMoved() override {
    culling_ = LayerCulling(scene_.scene(), ShadowMapKind::Cube, ShadowMapCulling::Frustum);
    closedParts_.positionsMoved();
    return true;
  }

  uint64_t memoryBytes() const override {
    return sides_.memoryBytes() + closedParts_.memoryBytes() + heads_.bytes + next_.bytes + pool_.size +
           shadowed_.bytes + windows_.size + heat_.size + projections_.size + tiles_.size + counters_.memoryBytes();
  }

 private:
  uint32_t layers() const { return threshold_ > 0 ? 1 + rectangles_ : 1; }

  void createPipelines() {
    const GBufferTargets& t = gbuffer_.targets();
    bindings_ = computeBindings(context_,
                                {&scene_.positions(), &scene_.triangles(), &sides_.sides(), *heads_.view, *next_.view, *shadowed_.view,
                                 &windows_, *t.position.view, *t.triangle.view, *t.mask.view, &heat_, &projections_,
                                 &counters_.buffer(), &pool_, &tiles_, &closedParts_.partOf(), &closedParts_.rules()},
                                sizeof(LightGridFrame), stages_);
    const OftsConstants constants{depthBound_, heatSize_, threshold_, counters_.counting() ? VK_TRUE : VK_FALSE,
                                  std::max<uint32_t>(tileCapacity_, 1), splitOf(rectangles_),
                                  uint32_t(0xffffffffu / std::max<uint64_t>(pixelsOf(gbuffer_.targets()), 1))};
    const std::array entries = {vk::SpecializationMapEntry(0, offsetof(OftsConstants, depthBound), sizeof(VkBool32)),
                                vk::SpecializationMapEntry(3, offsetof(OftsConstants, heatSize), sizeof(uint32_t)),
                                vk::SpecializationMapEntry(4, offsetof(OftsConstants, threshold), sizeof(uint32_t)),
                                vk::SpecializationMapEntry(5, offsetof(OftsConstants, countWork), sizeof(VkBool32)),
                                vk::SpecializationMapEntry(6, offsetof(OftsConstants, tileCapacity), sizeof(uint32_t)),
                                vk::SpecializationMapEntry(7, offsetof(OftsConstants, split), sizeof(uint32_t)),
                                vk::SpecializationMapEntry(8, offsetof(OftsConstants, mostNodes), sizeof(uint32_t))};
    const vk::SpecializationInfo specialization(uint32_t(entries.size()), entries.data(), sizeof(constants),
                                                &constants);
    if (threshold_ > 0) {
      heatPipeline_ = bindings_.pipeline(context_, shader_ofts_heat_comp(), &specialization);
      projectionsPipeline_ = bindings_.pipeline(context_, shader_ofts_projections_comp(), &specialization);
      if (rectangles_ > 1) partsPipeline_ = bindings_.pipeline(context_, shader_ofts_parts_comp(), &specialization);
    }
    samplesPipeline_ = bindings_.pipeline(context_, shader_ofts_samples_comp(), &specialization);
    resolvePipeline_ = bindings_.pipeline(context_, shader_ofts_resolve_comp(), &specialization);
    everyTrianglePipeline_ = bindings_.pipeline(context_, shader_ofts_every_triangle_comp(), &specialization);
    if (coverage_ == OftsCoverage::Compute) {
      traversePipeline_ = bindings_.pipeline(context_, shader_ofts_traverse_comp(), &specialization);
      tilesPipeline_ = bindings_.pipeline(context_, shader_ofts_tiles_comp(), &specialization);
    } else {
      raster_.emplace(context_, bindings_, size_, depthBound_, coverage_ == OftsCoverage::Conservative);
    }
  }

  const Context& context_;
  const SceneResources& scene_;
  const GBufferPass& gbuffer_;
  uint32_t size_;
  bool depthBound_;
  uint32_t heatSize_;
  uint32_t threshold_;
  uint32_t rectangles_;
  OftsCoverage coverage_;
  vk::ShaderStageFlags stages_;
  LayerCulling culling_;
  LightSides sides_;
  ClosedPartRules closedParts_;
  WorkCounters counters_;
  Image heads_;
  Image next_;
  uint32_t poolNodes_;
  Buffer pool_;
  Image shadowed_;
  Buffer windows_;
  Buffer heat_;
  Buffer projections_;
  uint32_t tileCapacity_;
  Buffer tiles_;
  ComputeBindings bindings_;
  SharedPipeline heatPipeline_{nullptr};
  SharedPipeline projectionsPipeline_{nullptr};
  SharedPipeline partsPipeline_{nullptr};
  SharedPipeline samplesPipeline_{nullptr};
  SharedPipeline traversePipeline_{nullptr};
  SharedPipeline tilesPipeline_{nullptr};
  SharedPipeline everyTrianglePipeline_{nullptr};
  SharedPipeline resolvePipeline_{nullptr};
  std::optional<OftsRaster> raster_;
};

}  // namespace

std::unique_ptr<ShadowMethod> createOftsMethod(const MethodSetup& setup) { return std::make_unique<OftsMethod>(setup); }

uint64_t oftsMemoryEstimate(const WorkloadSize& size) {
  const uint64_t texels = LightGridOptions{}.oftsSize;
  const uint64_t pixels = uint64_t(size.width) * size.height;
  // A light side and the closed parts per triangle, heads and farthest depths per texel, a next
  // index and a shadow and a doubt bit per sample, the pool, the tile queue.
  return 4 * size.triangles + ClosedPartRules::memoryEstimate(size.triangles) + 2 * 4 * kFaces * texels * texels +
         4 * pixels + 2 * (pixels / 8 + 4) + windowBytes(1) + 4 + kProjectionBytes + kPoolHeaderBytes +
         kPoolNodeBytes * poolNodesFor(pixels) + kTileHeaderBytes + kTileBytes * tilesFor(uint32_t(texels), 1);
}

}  // namespace sombra::gpu
