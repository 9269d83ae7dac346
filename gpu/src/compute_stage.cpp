#include "compute_stage.hpp"

namespace sombra::gpu {

vk::raii::Pipeline ComputeBindings::pipeline(const Context& context, const std::vector<uint32_t>& spirv,
                                             const vk::SpecializationInfo* specialization) const {
  const vk::raii::ShaderModule shader = context.shaderModule(spirv);
  return vk::raii::Pipeline(
      context.device(), nullptr,
      vk::ComputePipelineCreateInfo(
          {}, vk::PipelineShaderStageCreateInfo({}, vk::ShaderStageFlagBits::eCompute, *shader, "main", specialization),
          *layout));
}

ComputeBindings computeBindings(const Context& context, const std::vector<StorageResource>& resources,
                                uint32_t pushBytes, vk::ShaderStageFlags stages) {
  const auto& device = context.device();
  const auto typeOf = [](const StorageResource& r) {
    return std::holds_alternative<vk::ImageView>(r) ? vk::DescriptorType::eStorageImage : vk::DescriptorType::eStorageBuffer;
  };
  std::vector<vk::DescriptorSetLayoutBinding> layoutBindings;
  uint32_t images = 0;
  for (const StorageResource& r : resources) {
    layoutBindings.emplace_back(uint32_t(layoutBindings.size()), typeOf(r), 1, stages);
    images += std::holds_alternative<vk::ImageView>(r) ? 1 : 0;
  }
  const uint32_t buffers = uint32_t(resources.size()) - images;
  std::vector<vk::DescriptorPoolSize> poolSizes;
  if (images > 0) poolSizes.emplace_back(vk::DescriptorType::eStorageImage, images);
  if (buffers > 0) poolSizes.emplace_back(vk::DescriptorType::eStorageBuffer, buffers);

  ComputeBindings b;
  b.setLayout = vk::raii::DescriptorSetLayout(device, vk::DescriptorSetLayoutCreateInfo({}, layoutBindings));
  b.pool = vk::raii::DescriptorPool(
      device, vk::DescriptorPoolCreateInfo(vk::DescriptorPoolCreateFlagBits::eFreeDescriptorSet, 1, poolSizes));
  b.set = std::move(vk::raii::DescriptorSets(device, vk::DescriptorSetAllocateInfo(*b.pool, *b.setLayout)).front());

  // Reserved up front: the writes point into these.
  std::vector<vk::DescriptorImageInfo> imageInfos;
  std::vector<vk::DescriptorBufferInfo> bufferInfos;
  imageInfos.reserve(images);
  bufferInfos.reserve(buffers);
  std::vector<vk::WriteDescriptorSet> writes;
  for (uint32_t i = 0; i < resources.size(); ++i) {
    if (const auto* view = std::get_if<vk::ImageView>(&resources[i])) {
      imageInfos.emplace_back(vk::Sampler{}, *view, vk::ImageLayout::eGeneral);
      writes.emplace_back(*b.set, i, 0, 1, vk::DescriptorType::eStorageImage, &imageInfos.back());
    } else {
      bufferInfos.emplace_back(*std::get<const Buffer*>(resources[i])->buffer, 0, VK_WHOLE_SIZE);
      writes.emplace_back(*b.set, i, 0, 1, vk::DescriptorType::eStorageBuffer, nullptr, &bufferInfos.back());
    }
  }
  device.updateDescriptorSets(writes, {});

  const vk::PushConstantRange push(stages, 0, pushBytes);
  const vk::DescriptorSetLayout setLayout = *b.setLayout;
  b.layout = vk::raii::PipelineLayout(device, vk::PipelineLayoutCreateInfo({}, setLayout, push));
  return b;
}

}  // namespace sombra::gpu
