#include "compute_stage.hpp"

namespace sombra::gpu {

SharedPipeline ComputeBindings::pipeline(const Context& context, const std::vector<uint32_t>& spirv,
                                         const vk::SpecializationInfo* specialization) const {
  return context.sharedComputePipeline(spirv, specialization, *layout, layoutKey);
}

namespace {

vk::DescriptorType descriptorType(const StorageResource& r) {
  return std::holds_alternative<vk::ImageView>(r) ? vk::DescriptorType::eStorageImage
                                                  : vk::DescriptorType::eStorageBuffer;
}

}  // namespace

ComputeBindings computeLayout(const Context& context, const std::vector<vk::DescriptorType>& types,
                              uint32_t pushBytes, vk::ShaderStageFlags stages) {
  const auto& device = context.device();
  std::vector<vk::DescriptorSetLayoutBinding> layoutBindings;
  for (const vk::DescriptorType type : types)
    layoutBindings.emplace_back(uint32_t(layoutBindings.size()), type, 1, stages);
  ComputeBindings b;
  b.setLayout = vk::raii::DescriptorSetLayout(device, vk::DescriptorSetLayoutCreateInfo({}, layoutBindings));
  const vk::PushConstantRange push(stages, 0, pushBytes);
  const vk::DescriptorSetLayout setLayout = *b.setLayout;
  b.layout = vk::raii::PipelineLayout(device, vk::PipelineLayoutCreateInfo({}, setLayout, push));
  const auto append = [&b](const void* bytes, size_t size) { b.layoutKey.append(static_cast<const char*>(bytes), size); };
  const VkShaderStageFlags stageBits = VkShaderStageFlags(stages);
  append(&pushBytes, sizeof pushBytes);
  append(&stageBits, sizeof stageBits);
  append(types.data(), types.size() * sizeof(vk::DescriptorType));
  return b;
}

StorageSet storageSet(const Context& context, vk::DescriptorSetLayout setLayout,
                      const std::vector<StorageResource>& resources) {
  const auto& device = context.device();
  uint32_t images = 0;
  for (const StorageResource& r : resources) images += std::holds_alternative<vk::ImageView>(r) ? 1 : 0;
  const uint32_t buffers = uint32_t(resources.size()) - images;
  std::vector<vk::DescriptorPoolSize> poolSizes;
  if (images > 0) poolSizes.emplace_back(vk::DescriptorType::eStorageImage, images);
  if (buffers > 0) poolSizes.emplace_back(vk::DescriptorType::eStorageBuffer, buffers);

  StorageSet s;
  s.pool = vk::raii::DescriptorPool(
      device, vk::DescriptorPoolCreateInfo(vk::DescriptorPoolCreateFlagBits::eFreeDescriptorSet, 1, poolSizes));
  s.set = std::move(vk::raii::DescriptorSets(device, vk::DescriptorSetAllocateInfo(*s.pool, setLayout)).front());

  // Reserved up front: the writes point into these.
  std::vector<vk::DescriptorImageInfo> imageInfos;
  std::vector<vk::DescriptorBufferInfo> bufferInfos;
  imageInfos.reserve(images);
  bufferInfos.reserve(buffers);
  std::vector<vk::WriteDescriptorSet> writes;
  for (uint32_t i = 0; i < resources.size(); ++i) {
    if (const auto* view = std::get_if<vk::ImageView>(&resources[i])) {
      imageInfos.emplace_back(vk::Sampler{}, *view, vk::ImageLayout::eGeneral);
      writes.emplace_back(*s.set, i, 0, 1, vk::DescriptorType::eStorageImage, &imageInfos.back());
    } else {
      bufferInfos.emplace_back(*std::get<const Buffer*>(resources[i])->buffer, 0, VK_WHOLE_SIZE);
      writes.emplace_back(*s.set, i, 0, 1, vk::DescriptorType::eStorageBuffer, nullptr, &bufferInfos.back());
    }
  }
  device.updateDescriptorSets(writes, {});
  return s;
}

ComputeBindings computeBindings(const Context& context, const std::vector<StorageResource>& resources,
                                uint32_t pushBytes, vk::ShaderStageFlags stages) {
  std::vector<vk::DescriptorType> types;
  for (const StorageResource& r : resources) types.push_back(descriptorType(r));
  ComputeBindings b = computeLayout(context, types, pushBytes, stages);
  StorageSet s = storageSet(context, *b.setLayout, resources);
  b.pool = std::move(s.pool);
  b.set = std::move(s.set);
  return b;
}

}  // namespace sombra::gpu
