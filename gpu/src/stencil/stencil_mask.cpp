#include "stencil/stencil_mask.hpp"

#include <array>

#include "shaders.hpp"
#include "sombra/util/check.hpp"

namespace sombra::gpu {

StencilMaskPass::StencilMaskPass(const Context& context, const GBufferPass& gbuffer) : gbuffer_(gbuffer) {
  const auto& device = context.device();
  const auto fragmentStage = vk::ShaderStageFlagBits::eFragment;
  const vk::DescriptorSetLayoutBinding binding(0, vk::DescriptorType::eStorageImage, 1, fragmentStage);
  setLayout_ = vk::raii::DescriptorSetLayout(device, vk::DescriptorSetLayoutCreateInfo({}, binding));
  const vk::DescriptorPoolSize poolSize(vk::DescriptorType::eStorageImage, 1);
  pool_ = vk::raii::DescriptorPool(
      device, vk::DescriptorPoolCreateInfo(vk::DescriptorPoolCreateFlagBits::eFreeDescriptorSet, 1, poolSize));
  descriptorSet_ = std::move(vk::raii::DescriptorSets(device, vk::DescriptorSetAllocateInfo(*pool_, *setLayout_)).front());
  const vk::DescriptorImageInfo triangle({}, *gbuffer.targets().triangle.view, vk::ImageLayout::eGeneral);
  device.updateDescriptorSets(vk::WriteDescriptorSet(*descriptorSet_, 0, 0, vk::DescriptorType::eStorageImage, triangle),
                              {});
  const vk::DescriptorSetLayout setLayout = *setLayout_;
  layout_ = vk::raii::PipelineLayout(device, vk::PipelineLayoutCreateInfo({}, setLayout));

  const vk::raii::ShaderModule vertex = context.shaderModule(shader_stencil_mask_vert());
  const vk::raii::ShaderModule fragment = context.shaderModule(shader_stencil_mask_frag());
  const std::array stages = {
      vk::PipelineShaderStageCreateInfo({}, vk::ShaderStageFlagBits::eVertex, *vertex, "main"),
      vk::PipelineShaderStageCreateInfo({}, fragmentStage, *fragment, "main")};
  const vk::PipelineVertexInputStateCreateInfo vertexInput;
  const vk::PipelineInputAssemblyStateCreateInfo assembly({}, vk::PrimitiveTopology::eTriangleList);
  const vk::PipelineViewportStateCreateInfo viewport({}, 1, nullptr, 1, nullptr);
  const vk::PipelineRasterizationStateCreateInfo raster({}, false, false, vk::PolygonMode::eFill,
                                                        vk::CullModeFlagBits::eNone, vk::FrontFace::eCounterClockwise,
                                                        false, 0.0f, 0.0f, 0.0f, 1.0f);
  const vk::PipelineMultisampleStateCreateInfo multisample({}, vk::SampleCountFlagBits::e1);
  const vk::StencilOpState nonZero(vk::StencilOp::eKeep, vk::StencilOp::eKeep, vk::StencilOp::eKeep,
                                   vk::CompareOp::eNotEqual, 0xff, 0, 0);
  const vk::PipelineDepthStencilStateCreateInfo depth({}, false, false, vk::CompareOp::eAlways, false, true, nonZero,
                                                      nonZero);
  const vk::PipelineColorBlendAttachmentState write(false, {}, {}, {}, {}, {}, {}, vk::ColorComponentFlagBits::eR);
  const vk::PipelineColorBlendStateCreateInfo blend({}, false, {}, write);
  const std::array dynamic = {vk::DynamicState::eViewport, vk::DynamicState::eScissor};
  const vk::PipelineDynamicStateCreateInfo dynamicState({}, dynamic);
  const vk::Format maskFormat = gbuffer.targets().mask.format;
  const vk::PipelineRenderingCreateInfo rendering(0, maskFormat, vk::Format::eUndefined,
                                                  context.features().depthStencilFormat);
  vk::GraphicsPipelineCreateInfo info({}, stages, &vertexInput, &assembly, nullptr, &viewport, &raster, &multisample,
                                      &depth, &blend, &dynamicState, *layout_);
  info.pNext = &rendering;
  pipeline_ = context.createPipeline(info);
}

void StencilMaskPass::record(vk::CommandBuffer cmd, uint32_t layer) const {
  const auto& t = gbuffer_.targets();
  SOMBRA_CHECK_LT(layer, t.lightCount);
  const vk::ClearValue lit(vk::ClearColorValue(std::array<float, 4>{1.0f, 1.0f, 1.0f, 1.0f}));
  const vk::RenderingAttachmentInfo mask(*t.maskLayers[layer], vk::ImageLayout::eGeneral, {}, {}, {},
                                         vk::AttachmentLoadOp::eClear, vk::AttachmentStoreOp::eStore, lit);
  const vk::RenderingAttachmentInfo stencil(*t.depthStencil.view, vk::ImageLayout::eDepthStencilAttachmentOptimal, {}, {},
                                            {}, vk::AttachmentLoadOp::eLoad, vk::AttachmentStoreOp::eStore);
  const vk::Rect2D area({0, 0}, {t.width, t.height});
  cmd.beginRendering(vk::RenderingInfo({}, area, 1, 0, mask, nullptr, &stencil));
  cmd.setViewport(0, vk::Viewport(0.0f, 0.0f, float(t.width), float(t.height), 0.0f, 1.0f));
  cmd.setScissor(0, area);
  cmd.bindPipeline(vk::PipelineBindPoint::eGraphics, *pipeline_);
  cmd.bindDescriptorSets(vk::PipelineBindPoint::eGraphics, *layout_, 0, *descriptorSet_, {});
  cmd.draw(3, 1, 0, 0);
  cmd.endRendering();
}

}  // namespace sombra::gpu
