#include "view_samples/view_sample_clusters.hpp"

#include <array>

#include "compute_stage.hpp"
#include "shaders.hpp"
#include "sombra/util/check.hpp"

namespace sombra::gpu {
namespace {

struct Constants {
  glm::vec4 origin;
  glm::vec4 forward;
  uint32_t sliceCount;
  uint32_t capacity;
  uint32_t slotsPerCell;
};

}  // namespace

ClusterLayout clusterLayout(const std::vector<HierarchyLevel>& levels, bool pooled, uint64_t poolClusters) {
  SOMBRA_CHECK_GE(levels.size(), 2u);
  const HierarchyLevel& cells = levels[1];
  ClusterLayout layout;
  layout.pooled = pooled;
  layout.cells = uint64_t(cells.size.x) * cells.size.y;
  layout.capacity = !pooled           ? layout.cells * cells.tile.x * cells.tile.y
                    : poolClusters > 0 ? poolClusters
                                       : layout.cells * kPooledClustersPerCell;
  return layout;
}

ViewSampleClusters::ViewSampleClusters(const Context& context, const GBufferPass& gbuffer,
                                       const ViewSampleHierarchy& hierarchy, const ClusterLayout& layout)
    : layout_(layout), cells_(uint32_t(layout.cells)),
      slotsPerCell_(layout.pooled ? 0 : uint32_t(layout.capacity / layout.cells)) {
  using Usage = vk::BufferUsageFlagBits;
  cellClusters_ = context.createBuffer(layout.cells * kCellClusterBytes, Usage::eStorageBuffer, Memory::DeviceLocal,
                                        "cptsv cell clusters");
  clusters_ = context.createBuffer(layout.capacity * kClusterBytes, Usage::eStorageBuffer, Memory::DeviceLocal,
                                    "cptsv clusters");
  pool_ = context.createBuffer(16, Usage::eStorageBuffer | Usage::eTransferDst, Memory::DeviceLocal,
                                "cptsv cluster pool");

  const auto& device = context.device();
  const auto compute = vk::ShaderStageFlagBits::eCompute;
  std::array<vk::DescriptorSetLayoutBinding, 6> bindings;
  for (uint32_t i = 0; i < bindings.size(); ++i)
    bindings[i] = vk::DescriptorSetLayoutBinding(
        i, i < 2 ? vk::DescriptorType::eStorageImage : vk::DescriptorType::eStorageBuffer, 1, compute);
  setLayout_ = vk::raii::DescriptorSetLayout(device, vk::DescriptorSetLayoutCreateInfo({}, bindings));
  const std::array poolSizes = {vk::DescriptorPoolSize(vk::DescriptorType::eStorageImage, 2),
                                vk::DescriptorPoolSize(vk::DescriptorType::eStorageBuffer, 4)};
  descriptorPool_ = vk::raii::DescriptorPool(
      device, vk::DescriptorPoolCreateInfo(vk::DescriptorPoolCreateFlagBits::eFreeDescriptorSet, 1, poolSizes));
  set_ = std::move(vk::raii::DescriptorSets(device, vk::DescriptorSetAllocateInfo(*descriptorPool_, *setLayout_)).front());
  const GBufferTargets& t = gbuffer.targets();
  const std::array images = {vk::DescriptorImageInfo({}, *t.position.view, vk::ImageLayout::eGeneral),
                             vk::DescriptorImageInfo({}, *t.triangle.view, vk::ImageLayout::eGeneral)};
  const std::array<const Buffer*, 4> buffers = {&hierarchy.levelBuffer(), &cellClusters_, &clusters_, &pool_};
  std::array<vk::DescriptorBufferInfo, 4> bufferInfos;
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
  pipelineLayout_ = vk::raii::PipelineLayout(device, vk::PipelineLayoutCreateInfo({}, setLayout, push));
  const vk::raii::ShaderModule shader = context.shaderModule(shader_view_sample_clusters_comp());
  pipeline_ = vk::raii::Pipeline(device, nullptr,
                                 vk::ComputePipelineCreateInfo(
                                     {}, vk::PipelineShaderStageCreateInfo({}, compute, *shader, "main"), *pipelineLayout_));
}

void ViewSampleClusters::record(vk::CommandBuffer cmd, const ViewConstants& view, const DepthSlicing& slicing) const {
  using Stage = vk::PipelineStageFlagBits2;
  using Access = vk::AccessFlagBits2;
  // The previous frame's traversal has read the clusters this build overwrites.
  memoryBarrier(cmd, Stage::eComputeShader, Access::eShaderStorageRead | Access::eShaderStorageWrite,
                Stage::eTransfer | Stage::eComputeShader, Access::eTransferWrite | Access::eShaderStorageWrite);
  cmd.fillBuffer(*pool_.buffer, 0, VK_WHOLE_SIZE, 0);
  memoryBarrier(cmd, Stage::eTransfer, Access::eTransferWrite, Stage::eComputeShader,
                Access::eShaderStorageRead | Access::eShaderStorageWrite);
  cmd.bindPipeline(vk::PipelineBindPoint::eCompute, *pipeline_);
  cmd.bindDescriptorSets(vk::PipelineBindPoint::eCompute, *pipelineLayout_, 0, *set_, {});
  const Constants constants{glm::vec4(glm::vec3(view.origin), slicing.near),
                            glm::vec4(glm::vec3(view.forward), slicing.inverseLogRatio), slicing.count,
                            uint32_t(layout_.capacity), slotsPerCell_};
  cmd.pushConstants<Constants>(*pipelineLayout_, vk::ShaderStageFlagBits::eCompute, 0, constants);
  ComputeStage::dispatchRows(cmd, (cells_ + 63) / 64);
  memoryBarrier(cmd, Stage::eComputeShader, Access::eShaderStorageWrite, Stage::eComputeShader,
                Access::eShaderStorageRead);
}

}  // namespace sombra::gpu
