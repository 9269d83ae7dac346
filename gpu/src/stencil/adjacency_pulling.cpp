#include "stencil/adjacency_pulling.hpp"

#include <array>

namespace sombra::gpu {

AdjacencyPulling::AdjacencyPulling(const Context& context, const AdjacencyBuffers& adjacency, const Buffer& edges,
                                   vk::ShaderStageFlags stages)
    : stages_(stages) {
  const std::array<const Buffer*, 5> buffers = {&edges, &adjacency.opposites, &adjacency.planes, &adjacency.vertices,
                                                &adjacency.sorted};
  const auto& device = context.device();
  std::array<vk::DescriptorSetLayoutBinding, buffers.size()> bindings;
  std::array<vk::DescriptorBufferInfo, buffers.size()> infos;
  std::array<vk::WriteDescriptorSet, buffers.size()> writes;
  for (uint32_t i = 0; i < buffers.size(); ++i)
    bindings[i] = vk::DescriptorSetLayoutBinding(i, vk::DescriptorType::eStorageBuffer, 1, stages);
  setLayout_ = vk::raii::DescriptorSetLayout(device, vk::DescriptorSetLayoutCreateInfo({}, bindings));
  const vk::DescriptorPoolSize poolSize(vk::DescriptorType::eStorageBuffer, uint32_t(buffers.size()));
  pool_ = vk::raii::DescriptorPool(
      device, vk::DescriptorPoolCreateInfo(vk::DescriptorPoolCreateFlagBits::eFreeDescriptorSet, 1, poolSize));
  set_ = std::move(vk::raii::DescriptorSets(device, vk::DescriptorSetAllocateInfo(*pool_, *setLayout_)).front());
  for (uint32_t i = 0; i < buffers.size(); ++i) {
    infos[i] = vk::DescriptorBufferInfo(*buffers[i]->buffer, 0, VK_WHOLE_SIZE);
    writes[i] = vk::WriteDescriptorSet(*set_, i, 0, vk::DescriptorType::eStorageBuffer, {}, infos[i]);
  }
  device.updateDescriptorSets(writes, {});
  const vk::PushConstantRange push(stages, 0, sizeof(VolumeConstants));
  const vk::DescriptorSetLayout setLayout = *setLayout_;
  layout_ = vk::raii::PipelineLayout(device, vk::PipelineLayoutCreateInfo({}, setLayout, push));
}

void AdjacencyPulling::bind(vk::CommandBuffer cmd, const VolumeConstants& constants) const {
  cmd.bindDescriptorSets(vk::PipelineBindPoint::eGraphics, *layout_, 0, *set_, {});
  cmd.pushConstants<VolumeConstants>(*layout_, stages_, 0, constants);
}

}  // namespace sombra::gpu
