#include "view_samples/view_sample_hierarchy.hpp"

#include <algorithm>
#include <array>
#include <iterator>

#include "compute_stage.hpp"
#include "shaders.hpp"
#include "sombra/util/check.hpp"
#include "texel_image_rows.hpp"
#include "texel_table_image.hpp"
#include "view_samples/view_sample_boxes_constants.h"

namespace sombra::gpu {
namespace {

using glsl::BoxConstants;

// Children per cell for branching factor b: square where b is a square, else twice as wide as
// high on a wide grid and the other way round on a tall one.
glm::uvec2 tileShape(uint32_t b, bool wide) {
  if (b == 16) return {4, 4};
  if (b == 64) return {8, 8};
  const glm::uvec2 shape = b == 8 ? glm::uvec2(4, 2) : glm::uvec2(8, 4);
  return wide ? shape : glm::uvec2(shape.y, shape.x);
}

uint32_t words(glm::uvec2 size) { return (size.x * size.y + 31) / 32; }

}  // namespace

std::vector<HierarchyLevel> hierarchyLevels(uint32_t width, uint32_t height, uint32_t branching) {
  SOMBRA_CHECK(width > 0 && height > 0);
  SOMBRA_CHECK(std::find(std::begin(kBranchingFactors), std::end(kBranchingFactors), branching) !=
               std::end(kBranchingFactors));
  std::vector<HierarchyLevel> levels(1);
  levels[0].size = {width, height};
  levels[0].tile = glm::uvec2(1);
  uint32_t boxes = 0, marks = words(levels[0].size);
  do {
    const HierarchyLevel& below = levels.back();
    HierarchyLevel level{};
    level.tile = tileShape(branching, below.size.x >= below.size.y);
    level.size = (below.size + level.tile - 1u) / level.tile;
    level.footprintShift = below.footprintShift + glm::uvec2(glm::findLSB(glm::uvec2(level.tile)));
    level.boxOffset = boxes;
    level.markOffset = marks;
    boxes += kBoxesPerCell * level.size.x * level.size.y;
    marks += words(level.size);
    levels.push_back(level);
  } while (levels.back().size != glm::uvec2(1));
  return levels;
}

uint32_t hierarchyBoxCount(const std::vector<HierarchyLevel>& levels) {
  const HierarchyLevel& top = levels.back();
  return top.boxOffset + kBoxesPerCell * top.size.x * top.size.y;
}

uint32_t hierarchyMarkWords(const std::vector<HierarchyLevel>& levels) {
  return levels.back().markOffset + words(levels.back().size);
}

uint64_t hierarchyBoxTexels(uint64_t boxes) {
  return glsl::kTexelsPerCell * ((boxes + kBoxesPerCell - 1) / kBoxesPerCell);
}
uint64_t hierarchyBoxImageRows(uint64_t boxes) {
  return texelImageRows(hierarchyBoxTexels(boxes), glsl::kBoxImageWidth);
}
uint64_t hierarchyBoxImageBytes(uint64_t boxes) {
  return texelImageBytes(hierarchyBoxTexels(boxes), glsl::kBoxImageWidth);
}

ViewSampleHierarchy::ViewSampleHierarchy(const Context& context, const GBufferPass& gbuffer, uint32_t branching,
                                         float scale)
    : context_(context), scale_(scale),
      levels_(hierarchyLevels(gbuffer.targets().width, gbuffer.targets().height, branching)) {
  levelBuffer_ = uploadStorage(context_, levels_, {}, "hierarchy levels");
  boxes_ = createTexelTable(context_, hierarchyBoxTexels(hierarchyBoxCount(levels_)), glsl::kBoxImageWidth);

  const auto& device = context_.device();
  const auto compute = vk::ShaderStageFlagBits::eCompute;
  const std::array bindings = {vk::DescriptorSetLayoutBinding(0, vk::DescriptorType::eStorageImage, 1, compute),
                               vk::DescriptorSetLayoutBinding(1, vk::DescriptorType::eStorageImage, 1, compute),
                               vk::DescriptorSetLayoutBinding(2, vk::DescriptorType::eStorageBuffer, 1, compute),
                               vk::DescriptorSetLayoutBinding(3, vk::DescriptorType::eStorageImage, 1, compute)};
  setLayout_ = vk::raii::DescriptorSetLayout(device, vk::DescriptorSetLayoutCreateInfo({}, bindings));
  const std::array poolSizes = {vk::DescriptorPoolSize(vk::DescriptorType::eStorageImage, 3),
                                vk::DescriptorPoolSize(vk::DescriptorType::eStorageBuffer, 1)};
  pool_ = vk::raii::DescriptorPool(
      device, vk::DescriptorPoolCreateInfo(vk::DescriptorPoolCreateFlagBits::eFreeDescriptorSet, 1, poolSizes));
  set_ = std::move(vk::raii::DescriptorSets(device, vk::DescriptorSetAllocateInfo(*pool_, *setLayout_)).front());
  const GBufferTargets& t = gbuffer.targets();
  const vk::DescriptorImageInfo position({}, *t.position.view, vk::ImageLayout::eGeneral);
  const vk::DescriptorImageInfo triangle({}, *t.triangle.view, vk::ImageLayout::eGeneral);
  const vk::DescriptorBufferInfo levels(*levelBuffer_.buffer, 0, VK_WHOLE_SIZE);
  const vk::DescriptorImageInfo boxes({}, *boxes_.view, vk::ImageLayout::eGeneral);
  device.updateDescriptorSets({vk::WriteDescriptorSet(*set_, 0, 0, vk::DescriptorType::eStorageImage, position),
                               vk::WriteDescriptorSet(*set_, 1, 0, vk::DescriptorType::eStorageImage, triangle),
                               vk::WriteDescriptorSet(*set_, 2, 0, vk::DescriptorType::eStorageBuffer, {}, levels),
                               vk::WriteDescriptorSet(*set_, 3, 0, vk::DescriptorType::eStorageImage, boxes)},
                              {});
  const vk::PushConstantRange push(compute, 0, sizeof(BoxConstants));
  const vk::DescriptorSetLayout setLayout = *setLayout_;
  layout_ = vk::raii::PipelineLayout(device, vk::PipelineLayoutCreateInfo({}, setLayout, push));
  const vk::raii::ShaderModule shader = context_.shaderModule(shader_view_sample_boxes_comp());
  pipeline_ = context_.createPipeline(
      vk::ComputePipelineCreateInfo({}, vk::PipelineShaderStageCreateInfo({}, compute, *shader, "main"), *layout_));
}

void ViewSampleHierarchy::record(vk::CommandBuffer cmd) const {
  using Stage = vk::PipelineStageFlagBits2;
  using Access = vk::AccessFlagBits2;
  // The previous frame's traversal has read the boxes this build overwrites, every one.
  imageBarrier(cmd, *boxes_.image, vk::ImageAspectFlagBits::eColor, vk::ImageLayout::eUndefined,
               vk::ImageLayout::eGeneral, Stage::eComputeShader, Access::eShaderStorageRead, Stage::eComputeShader,
               Access::eShaderStorageWrite);
  cmd.bindPipeline(vk::PipelineBindPoint::eCompute, *pipeline_);
  cmd.bindDescriptorSets(vk::PipelineBindPoint::eCompute, *layout_, 0, *set_, {});
  for (uint32_t level = 1; level < levels_.size(); ++level) {
    if (level > 1)
      memoryBarrier(cmd, Stage::eComputeShader, Access::eShaderStorageWrite, Stage::eComputeShader,
                    Access::eShaderStorageRead);
    cmd.pushConstants<BoxConstants>(*layout_, vk::ShaderStageFlagBits::eCompute, 0, BoxConstants{level, scale_});
    const glm::uvec2 size = levels_[level].size;
    ComputeStage::dispatchRows(cmd, (size.x * size.y + 63) / 64);
  }
  memoryBarrier(cmd, Stage::eComputeShader, Access::eShaderStorageWrite, Stage::eComputeShader,
                Access::eShaderStorageRead);
}

}  // namespace sombra::gpu
