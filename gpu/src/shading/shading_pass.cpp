#include "shading/shading_pass.hpp"

#include <array>
#include <cstring>

#include "shaders.hpp"
#include "shading/shading_constants.h"
#include "sombra/image/shading.hpp"
#include "sombra/util/check.hpp"

namespace sombra::gpu {
namespace {

using Parameters = glsl::ShadingConstants;

constexpr vk::Format kShadedFormat = vk::Format::eR8G8B8A8Unorm;

vk::raii::Pipeline computePipeline(const Context& context, vk::PipelineLayout layout, const glm::uvec2& group) {
  const vk::raii::ShaderModule shader = context.shaderModule(shader_shading_comp());
  const std::array entries = {vk::SpecializationMapEntry(0, 0, sizeof(uint32_t)),
                              vk::SpecializationMapEntry(1, sizeof(uint32_t), sizeof(uint32_t))};
  const vk::SpecializationInfo specialization(uint32_t(entries.size()), entries.data(), sizeof(group), &group);
  return context.createPipeline(vk::ComputePipelineCreateInfo(
      {}, vk::PipelineShaderStageCreateInfo({}, vk::ShaderStageFlagBits::eCompute, *shader, "main", &specialization),
      layout));
}

// shading.vert.glsl's triangle over a viewport of the image, no depth, no blending.
vk::raii::Pipeline fragmentPipeline(const Context& context, vk::PipelineLayout layout, uint32_t width, uint32_t height) {
  const vk::raii::ShaderModule vertex = context.shaderModule(shader_shading_vert());
  const vk::raii::ShaderModule fragment = context.shaderModule(shader_shading_frag());
  const std::array stages = {
      vk::PipelineShaderStageCreateInfo({}, vk::ShaderStageFlagBits::eVertex, *vertex, "main"),
      vk::PipelineShaderStageCreateInfo({}, vk::ShaderStageFlagBits::eFragment, *fragment, "main")};
  const vk::PipelineVertexInputStateCreateInfo vertexInput;
  const vk::PipelineInputAssemblyStateCreateInfo assembly({}, vk::PrimitiveTopology::eTriangleList);
  const vk::Viewport viewport(0.0f, 0.0f, float(width), float(height), 0.0f, 1.0f);
  const vk::Rect2D scissor({0, 0}, {width, height});
  const vk::PipelineViewportStateCreateInfo viewportState({}, viewport, scissor);
  const vk::PipelineRasterizationStateCreateInfo raster({}, false, false, vk::PolygonMode::eFill,
                                                        vk::CullModeFlagBits::eNone, vk::FrontFace::eCounterClockwise,
                                                        false, 0.0f, 0.0f, 0.0f, 1.0f);
  const vk::PipelineMultisampleStateCreateInfo multisample({}, vk::SampleCountFlagBits::e1);
  const vk::PipelineDepthStencilStateCreateInfo depth;
  const vk::PipelineColorBlendAttachmentState noBlend(false, {}, {}, {}, {}, {}, {},
                                                      vk::ColorComponentFlagBits::eR | vk::ColorComponentFlagBits::eG |
                                                          vk::ColorComponentFlagBits::eB | vk::ColorComponentFlagBits::eA);
  const vk::PipelineColorBlendStateCreateInfo blend({}, false, {}, noBlend);
  const vk::PipelineRenderingCreateInfo rendering(0, kShadedFormat);
  vk::GraphicsPipelineCreateInfo info({}, stages, &vertexInput, &assembly, nullptr, &viewportState, &raster, &multisample,
                                      &depth, &blend, nullptr, layout);
  info.pNext = &rendering;
  return context.createPipeline(info);
}

}  // namespace

ShadingPass::ShadingPass(const Context& context, const SceneResources& scene, const GBufferPass& gbuffer,
                         FrameOptions::ShadingGroup shape)
    : gbuffer_(gbuffer),
      fragment_(shape == FrameOptions::ShadingGroup::Fragment),
      group_(shape == FrameOptions::ShadingGroup::Tile8x8 ? glm::uvec2(8, 8) : glm::uvec2(64, 1)) {
  const auto& t = gbuffer.targets();
  using Usage = vk::ImageUsageFlagBits;
  shaded_ = context.createImage(t.width, t.height, kShadedFormat,
                                (fragment_ ? Usage::eColorAttachment : Usage::eStorage) | Usage::eTransferSrc,
                                vk::ImageAspectFlagBits::eColor);
  lights_ = context.createBuffer(vk::DeviceSize(kFramesInFlight) * t.lightCount * sizeof(glm::vec4),
                                 vk::BufferUsageFlagBits::eStorageBuffer, Memory::HostVisible);

  // glsl/shaded_pixel.glslh's bindings: 0-3 the G-buffer's images and the masks, 5-6 the buffers;
  // 4 the shaded image where the compute pass stores it.
  const auto& device = context.device();
  const auto stage = fragment_ ? vk::ShaderStageFlagBits::eFragment : vk::ShaderStageFlagBits::eCompute;
  const uint32_t images = fragment_ ? 4 : 5;
  std::vector<vk::DescriptorSetLayoutBinding> bindings;
  for (uint32_t i = 0; i < images; ++i) bindings.emplace_back(i, vk::DescriptorType::eStorageImage, 1, stage);
  for (uint32_t i = 5; i < 7; ++i) bindings.emplace_back(i, vk::DescriptorType::eStorageBuffer, 1, stage);
  setLayout_ = vk::raii::DescriptorSetLayout(device, vk::DescriptorSetLayoutCreateInfo({}, bindings));
  const std::array sizes = {vk::DescriptorPoolSize(vk::DescriptorType::eStorageImage, images),
                            vk::DescriptorPoolSize(vk::DescriptorType::eStorageBuffer, 2)};
  pool_ = vk::raii::DescriptorPool(device,
                                   vk::DescriptorPoolCreateInfo(vk::DescriptorPoolCreateFlagBits::eFreeDescriptorSet, 1, sizes));
  set_ = std::move(vk::raii::DescriptorSets(device, vk::DescriptorSetAllocateInfo(*pool_, *setLayout_)).front());
  const std::array imageInfos = {
      vk::DescriptorImageInfo({}, *t.position.view, vk::ImageLayout::eGeneral),
      vk::DescriptorImageInfo({}, *t.normal.view, vk::ImageLayout::eGeneral),
      vk::DescriptorImageInfo({}, *t.triangle.view, vk::ImageLayout::eGeneral),
      vk::DescriptorImageInfo({}, *t.mask.view, vk::ImageLayout::eGeneral),
      vk::DescriptorImageInfo({}, *shaded_.view, vk::ImageLayout::eGeneral)};
  const vk::DescriptorBufferInfo colorInfo(*scene.triangleColors().buffer, 0, VK_WHOLE_SIZE);
  const vk::DescriptorBufferInfo lightInfo(*lights_.buffer, 0, VK_WHOLE_SIZE);
  std::vector<vk::WriteDescriptorSet> writes;
  for (uint32_t i = 0; i < images; ++i)
    writes.emplace_back(*set_, i, 0, vk::DescriptorType::eStorageImage, imageInfos[i]);
  writes.emplace_back(*set_, 5, 0, vk::DescriptorType::eStorageBuffer, nullptr, colorInfo);
  writes.emplace_back(*set_, 6, 0, vk::DescriptorType::eStorageBuffer, nullptr, lightInfo);
  device.updateDescriptorSets(writes, {});
  const vk::PushConstantRange push(stage, 0, sizeof(Parameters));
  const vk::DescriptorSetLayout setLayout = *setLayout_;
  layout_ = vk::raii::PipelineLayout(device, vk::PipelineLayoutCreateInfo({}, setLayout, push));
  pipeline_ = fragment_ ? fragmentPipeline(context, *layout_, t.width, t.height) : computePipeline(context, *layout_, group_);
  context.submitAndWait([&](vk::CommandBuffer cmd) {
    imageBarrier(cmd, *shaded_.image, vk::ImageAspectFlagBits::eColor, vk::ImageLayout::eUndefined,
                 vk::ImageLayout::eGeneral, vk::PipelineStageFlagBits2::eNone, {}, writeStage(), writeAccess());
  });
}

vk::PipelineStageFlags2 ShadingPass::readStage() const {
  return fragment_ ? vk::PipelineStageFlagBits2::eFragmentShader : vk::PipelineStageFlagBits2::eComputeShader;
}

vk::PipelineStageFlags2 ShadingPass::writeStage() const {
  return fragment_ ? vk::PipelineStageFlagBits2::eColorAttachmentOutput : vk::PipelineStageFlagBits2::eComputeShader;
}

vk::AccessFlags2 ShadingPass::writeAccess() const {
  return fragment_ ? vk::AccessFlagBits2::eColorAttachmentWrite : vk::AccessFlagBits2::eShaderStorageWrite;
}

void ShadingPass::record(vk::CommandBuffer cmd, uint32_t slot, const std::vector<glm::vec4>& lights) const {
  using Stage = vk::PipelineStageFlagBits2;
  using Access = vk::AccessFlagBits2;
  const auto& t = gbuffer_.targets();
  SOMBRA_CHECK_EQ(lights.size(), t.lightCount);
  SOMBRA_CHECK_LT(slot, kFramesInFlight);
  const uint32_t first = slot * t.lightCount;
  std::memcpy(static_cast<glm::vec4*>(lights_.mapped) + first, lights.data(), lights.size() * sizeof(glm::vec4));
  // The mask is written by a compute shader or as a colour attachment; the previous frame's
  // read-back copy (if any) has read the shaded image.
  memoryBarrier(cmd, Stage::eComputeShader | Stage::eColorAttachmentOutput | Stage::eCopy,
                Access::eShaderStorageWrite | Access::eColorAttachmentWrite | Access::eTransferRead,
                readStage() | writeStage(), Access::eShaderStorageRead | writeAccess());
  const Parameters parameters{glm::vec4(kBackground, 1.0f), kAmbient, t.lightCount, first};
  if (!fragment_) {
    cmd.bindPipeline(vk::PipelineBindPoint::eCompute, *pipeline_);
    cmd.bindDescriptorSets(vk::PipelineBindPoint::eCompute, *layout_, 0, *set_, {});
    cmd.pushConstants<Parameters>(*layout_, vk::ShaderStageFlagBits::eCompute, 0, parameters);
    cmd.dispatch((t.width + group_.x - 1) / group_.x, (t.height + group_.y - 1) / group_.y, 1);
    return;
  }
  // Every pixel is shaded: the old contents need not be loaded.
  const vk::RenderingAttachmentInfo target(*shaded_.view, vk::ImageLayout::eGeneral, {}, {}, {},
                                           vk::AttachmentLoadOp::eDontCare, vk::AttachmentStoreOp::eStore);
  cmd.beginRendering(vk::RenderingInfo({}, vk::Rect2D({0, 0}, {t.width, t.height}), 1, 0, target));
  cmd.bindPipeline(vk::PipelineBindPoint::eGraphics, *pipeline_);
  cmd.bindDescriptorSets(vk::PipelineBindPoint::eGraphics, *layout_, 0, *set_, {});
  cmd.pushConstants<Parameters>(*layout_, vk::ShaderStageFlagBits::eFragment, 0, parameters);
  cmd.draw(3, 1, 0, 0);
  cmd.endRendering();
}

}  // namespace sombra::gpu
