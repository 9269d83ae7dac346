#include "stencil/shadow_volume_pass.hpp"

#include <array>

#include <fmt/core.h>

#include "shaders.hpp"

namespace sombra::gpu {
namespace {

// Light caps lie on the surfaces they cap, but their corners come in another order than the
// G-buffer's, so their interpolated depth can differ from it by a rounding. A lit sample on a
// light-facing triangle must see its own cap fail the depth test (z-fail counts that entry, which
// cancels the exit through the dark cap), so caps are pushed away from the camera by a few
// depth units (reversed depth: negative bias).
constexpr float kCapBiasConstant = -8.0f;
constexpr float kCapBiasSlope = -1.0f;

void draw(vk::CommandBuffer cmd, const VolumeTriangles& triangles) {
  if (triangles.indirect) {
    cmd.bindVertexBuffers(0, triangles.vertices, vk::DeviceSize(0));
    cmd.drawIndirect(triangles.indirect, triangles.indirectOffset, 1, sizeof(vk::DrawIndirectCommand));
  } else if (triangles.count > 0) {
    cmd.bindVertexBuffers(0, triangles.vertices, vk::DeviceSize(0));
    cmd.draw(3 * triangles.count, 1, 3 * triangles.firstTriangle, 0);
  }
}

}  // namespace

ShadowVolumePass::ShadowVolumePass(const Context& context, const GBufferPass& gbuffer, const ViewConstants& view,
                                   const char* method)
    : gbuffer_(gbuffer), viewProjection_(view.viewProjection), mask_(context, gbuffer) {
  Context::require(context.features().depthClamp, fmt::format("method {}", method), "depthClamp");
  const auto& device = context.device();
  const vk::PushConstantRange push(vk::ShaderStageFlagBits::eVertex, 0, sizeof(glm::mat4));
  layout_ = vk::raii::PipelineLayout(device, vk::PipelineLayoutCreateInfo({}, {}, push));
  const vk::raii::ShaderModule vertex = context.shaderModule(shader_shadow_volume_vert());
  const vk::raii::ShaderModule fragment = context.shaderModule(shader_shadow_volume_frag());
  const std::array stages = {
      vk::PipelineShaderStageCreateInfo({}, vk::ShaderStageFlagBits::eVertex, *vertex, "main"),
      vk::PipelineShaderStageCreateInfo({}, vk::ShaderStageFlagBits::eFragment, *fragment, "main")};
  const vk::VertexInputBindingDescription binding(0, sizeof(glm::vec4));
  const vk::VertexInputAttributeDescription attribute(0, 0, vk::Format::eR32G32B32A32Sfloat, 0);
  const vk::PipelineVertexInputStateCreateInfo vertexInput({}, binding, attribute);
  const vk::PipelineInputAssemblyStateCreateInfo assembly({}, vk::PrimitiveTopology::eTriangleList);
  const vk::PipelineViewportStateCreateInfo viewport({}, 1, nullptr, 1, nullptr);
  // Depth clamp instead of clipping: dark caps at infinity (depth 0) and volume parts in front
  // of the near plane still count.
  const vk::PipelineRasterizationStateCreateInfo raster({}, true, false, vk::PolygonMode::eFill,
                                                        vk::CullModeFlagBits::eNone, vk::FrontFace::eCounterClockwise,
                                                        true, 0.0f, 0.0f, 0.0f, 1.0f);
  const vk::PipelineMultisampleStateCreateInfo multisample({}, vk::SampleCountFlagBits::e1);
  // Z-fail: count the volume faces behind the visible surface (reversed depth: behind = not
  // greater). Triangles are wound outwards: a back face seen behind the sample is an exit
  // behind it, i.e. the sample is inside one more volume.
  const vk::StencilOpState front(vk::StencilOp::eKeep, vk::StencilOp::eKeep, vk::StencilOp::eDecrementAndWrap,
                                 vk::CompareOp::eAlways, 0xff, 0xff, 0);
  const vk::StencilOpState back(vk::StencilOp::eKeep, vk::StencilOp::eKeep, vk::StencilOp::eIncrementAndWrap,
                                vk::CompareOp::eAlways, 0xff, 0xff, 0);
  const vk::PipelineDepthStencilStateCreateInfo depth({}, true, false, vk::CompareOp::eGreater, false, true, front, back);
  const vk::PipelineColorBlendStateCreateInfo blend({}, false, {}, {});
  const std::array dynamic = {vk::DynamicState::eViewport, vk::DynamicState::eScissor, vk::DynamicState::eDepthBias};
  const vk::PipelineDynamicStateCreateInfo dynamicState({}, dynamic);
  const vk::Format format = context.features().depthStencilFormat;
  const vk::PipelineRenderingCreateInfo rendering(0, {}, format, format);
  vk::GraphicsPipelineCreateInfo info({}, stages, &vertexInput, &assembly, nullptr, &viewport, &raster, &multisample,
                                      &depth, &blend, &dynamicState, *layout_);
  info.pNext = &rendering;
  pipeline_ = vk::raii::Pipeline(device, nullptr, info);
}

void ShadowVolumePass::record(vk::CommandBuffer cmd, uint32_t slot, StageTimer& timer, const VolumeTriangles& sides,
                              const VolumeTriangles& darkCaps, const VolumeTriangles& lightCaps) const {
  const auto& t = gbuffer_.targets();
  const vk::RenderingAttachmentInfo depthStencil(*t.depthStencil.view, vk::ImageLayout::eDepthStencilAttachmentOptimal,
                                                 {}, {}, {}, vk::AttachmentLoadOp::eLoad, vk::AttachmentStoreOp::eStore);
  const vk::Rect2D area({0, 0}, {t.width, t.height});
  // Two render pass instances, so that the timestamp between them is followed by its barrier
  // (not allowed inside dynamic rendering).
  const auto begin = [&](float biasConstant, float biasSlope) {
    // Set one by one: the constructor taking an empty colour list would bind these as colours.
    cmd.beginRendering(vk::RenderingInfo().setRenderArea(area).setLayerCount(1).setPDepthAttachment(&depthStencil)
                           .setPStencilAttachment(&depthStencil));
    cmd.setViewport(0, vk::Viewport(0.0f, 0.0f, float(t.width), float(t.height), 0.0f, 1.0f));
    cmd.setScissor(0, area);
    cmd.bindPipeline(vk::PipelineBindPoint::eGraphics, *pipeline_);
    cmd.pushConstants<glm::mat4>(*layout_, vk::ShaderStageFlagBits::eVertex, 0, viewProjection_);
    cmd.setDepthBias(biasConstant, 0.0f, biasSlope);
  };
  begin(0.0f, 0.0f);
  draw(cmd, sides);
  cmd.endRendering();
  timer.mark(cmd, slot, "sides");
  begin(0.0f, 0.0f);
  draw(cmd, darkCaps);
  cmd.setDepthBias(kCapBiasConstant, 0.0f, kCapBiasSlope);
  draw(cmd, lightCaps);
  cmd.endRendering();
  timer.mark(cmd, slot, "caps");
  mask_.record(cmd);
  timer.mark(cmd, slot, "mask");
}

}  // namespace sombra::gpu
