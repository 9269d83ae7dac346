#include "view_samples/view_sample_key_hierarchy.hpp"

#include <algorithm>

#include "shaders.hpp"
#include "sombra/util/check.hpp"
#include "texel_image_rows.hpp"
#include "texel_table_image.hpp"
#include "view_samples/view_sample_boxes_constants.h"
#include "view_samples/view_sample_key_cluster_layout.h"
#include "view_samples/view_sample_key_hierarchy_constants.h"

namespace sombra::gpu {
namespace {

using Constants = glsl::KeyConstants;

uint32_t words(uint64_t bits) { return uint32_t((bits + 31) / 32); }
// Bits that hold every value below `count` (> 0).
uint32_t bitsFor(uint32_t count) { return count <= 1 ? 0 : uint32_t(glm::findMSB(count - 1)) + 1; }

uint64_t capacity(const std::vector<HierarchyLevel>& levels) { return levels[1].size.x; }
uint64_t sortBlocks(uint64_t keys) { return (keys + glsl::kKeySortBlock - 1) / glsl::kKeySortBlock; }
// The control buffer: the cluster count, padding, then the place pass's indirect dispatch.
constexpr vk::DeviceSize kControlBytes = 32;
constexpr vk::DeviceSize kPlaceArgsOffset = 16;

}  // namespace

std::vector<HierarchyLevel> keyHierarchyLevels(uint32_t width, uint32_t height, uint32_t branching) {
  const std::vector<HierarchyLevel> tiles = hierarchyLevels(width, height, branching);
  std::vector<HierarchyLevel> levels = {tiles[0]};
  uint32_t boxes = 0, marks = words(uint64_t(width) * height);
  do {
    const bool clusters = levels.size() == 1;
    HierarchyLevel level{};
    level.size = {clusters ? width * height : (levels.back().size.x + branching - 1) / branching, 1};
    level.tile = clusters ? glm::uvec2(tiles[1].tile) : glm::uvec2(branching, 1);
    level.boxOffset = boxes;
    level.markOffset = marks;
    boxes += kBoxesPerCell * level.size.x;
    marks += words(level.size.x);
    levels.push_back(level);
  } while (levels.back().size.x > 1);
  return levels;
}

uint64_t keySlotImageRows(const std::vector<HierarchyLevel>& levels) {
  return texelImageRows(glsl::kTexelsPerKeySlot * capacity(levels), glsl::kKeySlotImageWidth);
}

uint64_t keySlotImageBytes(const std::vector<HierarchyLevel>& levels) {
  return texelImageBytes(glsl::kTexelsPerKeySlot * capacity(levels), glsl::kKeySlotImageWidth);
}

uint64_t keyHierarchyBuildBytes(const std::vector<HierarchyLevel>& levels) {
  const uint64_t slots = capacity(levels);
  const uint64_t pixels = uint64_t(levels[0].size.x) * levels[0].size.y;
  return keySlotImageBytes(levels) + texelImageBytes(2 * slots, glsl::kKeySlotImageWidth) +
         slots * (sizeof(glsl::KeyCluster) + sizeof(uint32_t)) + 4 * pixels +
         4 * uint64_t(glsl::kKeyDigits) * sortBlocks(slots) + kControlBytes;
}

ViewSampleKeyHierarchy::ViewSampleKeyHierarchy(const Context& context, const GBufferPass& gbuffer, uint32_t branching,
                                               float scale)
    : gbuffer_(gbuffer), scale_(scale), branching_(branching),
      levels_(keyHierarchyLevels(gbuffer.targets().width, gbuffer.targets().height, branching)) {
  using Usage = vk::BufferUsageFlagBits;
  const GBufferTargets& t = gbuffer.targets();
  const glm::uvec2 tile = levels_[1].tile;
  tiles_ = ((t.width + tile.x - 1) / tile.x) * ((t.height + tile.y - 1) / tile.y);
  const uint64_t slots = capacity(levels_);
  levelBuffer_ = uploadStorage(context, levels_, {}, "key hierarchy levels");
  boxes_ = createTexelTable(context, hierarchyBoxTexels(hierarchyBoxCount(levels_)), glsl::kBoxImageWidth);
  const auto storage = [&](uint64_t bytes, const char* what, vk::BufferUsageFlags extra = {}) {
    return context.createBuffer(bytes, Usage::eStorageBuffer | extra, Memory::DeviceLocal, what);
  };
  slots_ = createTexelTable(context, glsl::kTexelsPerKeySlot * slots, glsl::kKeySlotImageWidth);
  sortedClusters_ = storage(slots * sizeof(glsl::KeyCluster), "key hierarchy sorted clusters");
  pixelSlots_ = context.createImage(t.width, t.height, vk::Format::eR32Uint, vk::ImageUsageFlagBits::eStorage,
                                    vk::ImageAspectFlagBits::eColor);
  places_ = storage(slots * sizeof(uint32_t), "key hierarchy places");
  control_ = storage(kControlBytes, "key hierarchy control", Usage::eIndirectBuffer | Usage::eTransferDst);
  sort_ = createTexelTable(context, 2 * slots, glsl::kKeySlotImageWidth);
  counts_ = storage(uint64_t(glsl::kKeyDigits) * sortBlocks(slots) * sizeof(uint32_t), "key hierarchy counts");
  bindings_ = computeBindings(context,
                              {*t.position.view, *t.triangle.view, &levelBuffer_, *boxes_.view, *slots_.view,
                               &sortedClusters_, *pixelSlots_.view, &control_, *sort_.view, &counts_, &places_},
                              sizeof(Constants));
  clustersPipeline_ = bindings_.pipeline(context, shader_view_sample_key_clusters_comp());
  countPipeline_ = bindings_.pipeline(context, shader_view_sample_key_sort_count_comp());
  scanPipeline_ = bindings_.pipeline(context, shader_view_sample_key_sort_scan_comp());
  scatterPipeline_ = bindings_.pipeline(context, shader_view_sample_key_sort_scatter_comp());
  levelsPipeline_ = bindings_.pipeline(context, shader_view_sample_key_levels_comp());
  placePipeline_ = bindings_.pipeline(context, shader_view_sample_key_place_comp());
  boxesPipeline_ = bindings_.pipeline(context, shader_view_sample_boxes_comp());
}

uint64_t ViewSampleKeyHierarchy::memoryBytes() const {
  return levelBuffer_.size + boxes_.bytes + slots_.bytes + sortedClusters_.size + pixelSlots_.bytes + control_.size +
         sort_.bytes + counts_.size + places_.size;
}

void ViewSampleKeyHierarchy::record(vk::CommandBuffer cmd, const ViewConstants& view,
                                    const DepthSlicing& slicing) const {
  using Stage = vk::PipelineStageFlagBits2;
  using Access = vk::AccessFlagBits2;
  const GBufferTargets& t = gbuffer_.targets();
  const glm::uvec2 tile = levels_[1].tile;
  Constants constants{};
  constants.origin = glm::vec4(glm::vec3(view.origin), slicing.near);
  constants.forward = glm::vec4(glm::vec3(view.forward), slicing.inverseLogRatio);
  constants.sliceCount = slicing.count;
  constants.capacity = uint32_t(capacity(levels_));
  constants.bitsX = bitsFor((t.width + tile.x - 1) / tile.x);
  constants.bitsY = bitsFor((t.height + tile.y - 1) / tile.y);
  constants.bitsSlice = bitsFor(slicing.count);
  constants.topLevel = topLevel();
  constants.branching = branching_;
  constants.scale = scale_;
  const auto run = [&](const SharedPipeline& pipeline) {
    cmd.bindPipeline(vk::PipelineBindPoint::eCompute, *pipeline);
    cmd.pushConstants<Constants>(*bindings_.layout, vk::ShaderStageFlagBits::eCompute, 0, constants);
  };
  const auto computeToCompute = [&](Stage extraStage = {}, Access extraAccess = {}) {
    memoryBarrier(cmd, Stage::eComputeShader, Access::eShaderStorageWrite | Access::eShaderStorageRead,
                  Stage::eComputeShader | extraStage,
                  Access::eShaderStorageRead | Access::eShaderStorageWrite | extraAccess);
  };
  // The previous frame's traversal has read what this build overwrites; of the boxes, the slots
  // and the pixels' slots, it reads only those this build writes anew.
  for (const vk::Image image : {*boxes_.image, *slots_.image, *pixelSlots_.image, *sort_.image})
    imageBarrier(cmd, image, vk::ImageAspectFlagBits::eColor, vk::ImageLayout::eUndefined, vk::ImageLayout::eGeneral,
                 Stage::eComputeShader, Access::eShaderStorageRead, Stage::eComputeShader,
                 Access::eShaderStorageWrite);
  memoryBarrier(cmd, Stage::eComputeShader | Stage::eDrawIndirect,
                Access::eShaderStorageRead | Access::eShaderStorageWrite | Access::eIndirectCommandRead,
                Stage::eTransfer | Stage::eComputeShader, Access::eTransferWrite | Access::eShaderStorageWrite);
  cmd.fillBuffer(*control_.buffer, 0, VK_WHOLE_SIZE, 0);
  memoryBarrier(cmd, Stage::eTransfer, Access::eTransferWrite, Stage::eComputeShader,
                Access::eShaderStorageRead | Access::eShaderStorageWrite);
  cmd.bindDescriptorSets(vk::PipelineBindPoint::eCompute, *bindings_.layout, 0, *bindings_.set, {});
  run(clustersPipeline_);
  ComputeStage::dispatchRows(cmd, (tiles_ + 63) / 64);
  // Eight bits a pass, the lowest first; the sorted keys end in half `sortIn`.
  const uint32_t keyBits = constants.bitsX + constants.bitsY + constants.bitsSlice;
  const uint32_t blockGroups = uint32_t((sortBlocks(capacity(levels_)) + 63) / 64);
  for (uint32_t shift = 0; shift < keyBits; shift += glsl::kKeyDigitBits) {
    constants.shift = shift;
    computeToCompute();
    run(countPipeline_);
    ComputeStage::dispatchRows(cmd, blockGroups);
    computeToCompute();
    run(scanPipeline_);
    cmd.dispatch(1, 1, 1);
    computeToCompute();
    run(scatterPipeline_);
    ComputeStage::dispatchRows(cmd, blockGroups);
    constants.sortIn = 1 - constants.sortIn;
  }
  computeToCompute();
  run(levelsPipeline_);
  cmd.dispatch(1, 1, 1);
  computeToCompute(Stage::eDrawIndirect, Access::eIndirectCommandRead);
  run(placePipeline_);
  cmd.dispatchIndirect(*control_.buffer, kPlaceArgsOffset);
  cmd.bindPipeline(vk::PipelineBindPoint::eCompute, *boxesPipeline_);
  for (uint32_t level = 2; level < levels_.size(); ++level) {
    computeToCompute();
    cmd.pushConstants<glsl::BoxConstants>(*bindings_.layout, vk::ShaderStageFlagBits::eCompute, 0,
                                          glsl::BoxConstants{level, scale_});
    ComputeStage::dispatchRows(cmd, (levels_[level].size.x + 63) / 64);
  }
  memoryBarrier(cmd, Stage::eComputeShader, Access::eShaderStorageWrite, Stage::eComputeShader,
                Access::eShaderStorageRead);
}

}  // namespace sombra::gpu
