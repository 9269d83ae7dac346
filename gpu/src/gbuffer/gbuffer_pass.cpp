#include "gbuffer/gbuffer_pass.hpp"

#include <array>

#include "shaders.hpp"

namespace sombra::gpu {
namespace {

constexpr vk::Format kPositionFormat = vk::Format::eR32G32B32A32Sfloat;
constexpr vk::Format kTriangleFormat = vk::Format::eR32Uint;
constexpr vk::Format kMaskFormat = vk::Format::eR8Unorm;

}  // namespace

GBufferPass::GBufferPass(const Context& context, const SceneResources& scene, uint32_t width, uint32_t height,
                         uint32_t lightCount, bool planesFromVertices)
    : scene_(scene), planesFromVertices_(planesFromVertices) {
  const auto& features = context.features();
  Context::require(features.depthStencilFormat != vk::Format::eUndefined, "the G-buffer",
                   "a D32_SFLOAT_S8_UINT or D24_UNORM_S8_UINT depth-stencil attachment");
  Context::require(features.geometryShader, "the G-buffer", "geometryShader (gl_PrimitiveID in fragment shaders)");
  Context::require(features.r8StorageImage, "the shadow mask", "R8_UNORM storage images (shaderStorageImageExtendedFormats)");

  using Usage = vk::ImageUsageFlagBits;
  // Transfer destination: a caller's own G-buffer may replace the rasterized samples.
  const auto colorUsage = Usage::eColorAttachment | Usage::eStorage | Usage::eTransferSrc | Usage::eTransferDst;
  targets_.width = width;
  targets_.height = height;
  targets_.lightCount = lightCount;
  targets_.position = context.createImage(width, height, kPositionFormat, colorUsage, vk::ImageAspectFlagBits::eColor);
  targets_.normal = context.createImage(width, height, kPositionFormat, colorUsage, vk::ImageAspectFlagBits::eColor);
  targets_.triangle = context.createImage(width, height, kTriangleFormat, colorUsage, vk::ImageAspectFlagBits::eColor);
  targets_.depthStencil = context.createImage(width, height, features.depthStencilFormat,
                                              Usage::eDepthStencilAttachment | Usage::eSampled,
                                              vk::ImageAspectFlagBits::eDepth | vk::ImageAspectFlagBits::eStencil);
  const auto& device = context.device();
  targets_.depthView = vk::raii::ImageView(
      device, vk::ImageViewCreateInfo({}, *targets_.depthStencil.image, vk::ImageViewType::e2D, features.depthStencilFormat,
                                      {}, vk::ImageSubresourceRange(vk::ImageAspectFlagBits::eDepth, 0, 1, 0, 1)));
  // An array view even for one light, so that every shader declares the mask as image2DArray.
  const auto color = vk::ImageAspectFlagBits::eColor;
  // Transfer destination: the renderer writes the referee's decisions of doubted pixels back.
  targets_.mask = context.createImage(width, height, kMaskFormat,
                                      Usage::eStorage | Usage::eColorAttachment | Usage::eTransferSrc |
                                          Usage::eTransferDst,
                                      color, lightCount, true);
  for (uint32_t layer = 0; layer < lightCount; ++layer)
    targets_.maskLayers.emplace_back(device, vk::ImageViewCreateInfo({}, *targets_.mask.image, vk::ImageViewType::e2D,
                                                                     kMaskFormat, {},
                                                                     vk::ImageSubresourceRange(color, 0, 1, layer, 1)));

  const auto bufferStages = vk::ShaderStageFlagBits::eVertex | vk::ShaderStageFlagBits::eFragment;
  const std::array bindings = {vk::DescriptorSetLayoutBinding(0, vk::DescriptorType::eStorageBuffer, 1, bufferStages),
                               vk::DescriptorSetLayoutBinding(1, vk::DescriptorType::eStorageBuffer, 1, bufferStages)};
  setLayout_ = vk::raii::DescriptorSetLayout(device, vk::DescriptorSetLayoutCreateInfo({}, bindings));
  const vk::DescriptorPoolSize poolSize(vk::DescriptorType::eStorageBuffer, 2);
  descriptorPool_ = vk::raii::DescriptorPool(
      device, vk::DescriptorPoolCreateInfo(vk::DescriptorPoolCreateFlagBits::eFreeDescriptorSet, 1, poolSize));
  descriptorSet_ = std::move(vk::raii::DescriptorSets(device, vk::DescriptorSetAllocateInfo(*descriptorPool_, *setLayout_)).front());
  const vk::DescriptorBufferInfo positionInfo(*scene.positions().buffer, 0, VK_WHOLE_SIZE);
  const vk::DescriptorBufferInfo triangleInfo(*scene.triangles().buffer, 0, VK_WHOLE_SIZE);
  device.updateDescriptorSets(
      {vk::WriteDescriptorSet(*descriptorSet_, 0, 0, vk::DescriptorType::eStorageBuffer, {}, positionInfo),
       vk::WriteDescriptorSet(*descriptorSet_, 1, 0, vk::DescriptorType::eStorageBuffer, {}, triangleInfo)},
      {});

  const vk::PushConstantRange push(vk::ShaderStageFlagBits::eVertex | vk::ShaderStageFlagBits::eFragment, 0,
                                   sizeof(ViewConstants));
  const vk::DescriptorSetLayout setLayout = *setLayout_;
  layout_ = vk::raii::PipelineLayout(device, vk::PipelineLayoutCreateInfo({}, setLayout, push));

  const vk::raii::ShaderModule vertex =
      context.shaderModule(planesFromVertices ? shader_gbuffer_planes_vert() : shader_gbuffer_vert());
  const vk::raii::ShaderModule fragment =
      context.shaderModule(planesFromVertices ? shader_gbuffer_planes_frag() : shader_gbuffer_frag());
  const std::array stages = {
      vk::PipelineShaderStageCreateInfo({}, vk::ShaderStageFlagBits::eVertex, *vertex, "main"),
      vk::PipelineShaderStageCreateInfo({}, vk::ShaderStageFlagBits::eFragment, *fragment, "main")};
  const vk::VertexInputBindingDescription binding(0, sizeof(glm::vec3));
  const vk::VertexInputAttributeDescription attribute(0, 0, vk::Format::eR32G32B32Sfloat, 0);
  // The per-vertex planes pull the corners from the scene buffers.
  const vk::PipelineVertexInputStateCreateInfo vertexInput = planesFromVertices
                                                                 ? vk::PipelineVertexInputStateCreateInfo()
                                                                 : vk::PipelineVertexInputStateCreateInfo({}, binding, attribute);
  const vk::PipelineInputAssemblyStateCreateInfo assembly({}, vk::PrimitiveTopology::eTriangleList);
  const vk::PipelineViewportStateCreateInfo viewport({}, 1, nullptr, 1, nullptr);
  // Soups have arbitrary winding: both sides are surfaces.
  const vk::PipelineRasterizationStateCreateInfo raster({}, false, false, vk::PolygonMode::eFill,
                                                        vk::CullModeFlagBits::eNone, vk::FrontFace::eCounterClockwise,
                                                        false, 0, 0, 0, 1.0f);
  const vk::PipelineMultisampleStateCreateInfo multisample({}, vk::SampleCountFlagBits::e1);
  const vk::PipelineDepthStencilStateCreateInfo depth({}, true, true, vk::CompareOp::eGreater);
  const vk::PipelineColorBlendAttachmentState noBlend(false, {}, {}, {}, {}, {}, {},
                                                      vk::ColorComponentFlagBits::eR | vk::ColorComponentFlagBits::eG |
                                                          vk::ColorComponentFlagBits::eB | vk::ColorComponentFlagBits::eA);
  const std::array blends = {noBlend, noBlend, noBlend};
  const vk::PipelineColorBlendStateCreateInfo blend({}, false, {}, blends);
  const std::array dynamic = {vk::DynamicState::eViewport, vk::DynamicState::eScissor};
  const vk::PipelineDynamicStateCreateInfo dynamicState({}, dynamic);
  const std::array colorFormats = {kPositionFormat, kPositionFormat, kTriangleFormat};
  const vk::PipelineRenderingCreateInfo rendering(0, colorFormats, features.depthStencilFormat, features.depthStencilFormat);
  vk::GraphicsPipelineCreateInfo info({}, stages, &vertexInput, &assembly, nullptr, &viewport, &raster, &multisample,
                                      &depth, &blend, &dynamicState, *layout_);
  info.pNext = &rendering;
  pipeline_ = vk::raii::Pipeline(device, nullptr, info);
}

void GBufferPass::record(vk::CommandBuffer cmd, const ViewConstants& view) const {
  using Stage = vk::PipelineStageFlagBits2;
  using Access = vk::AccessFlagBits2;
  const auto color = vk::ImageAspectFlagBits::eColor;
  const auto depthStencil = vk::ImageAspectFlagBits::eDepth | vk::ImageAspectFlagBits::eStencil;
  // The previous frame's readers of these images are done with them (execution dependency).
  for (const Image* image : {&targets_.position, &targets_.normal, &targets_.triangle})
    imageBarrier(cmd, *image->image, color, vk::ImageLayout::eUndefined, vk::ImageLayout::eColorAttachmentOptimal,
                 Stage::eAllCommands, {}, Stage::eColorAttachmentOutput, Access::eColorAttachmentWrite);
  imageBarrier(cmd, *targets_.depthStencil.image, depthStencil, vk::ImageLayout::eUndefined,
               vk::ImageLayout::eDepthStencilAttachmentOptimal, Stage::eAllCommands, {},
               Stage::eEarlyFragmentTests | Stage::eLateFragmentTests,
               Access::eDepthStencilAttachmentRead | Access::eDepthStencilAttachmentWrite);
  imageBarrier(cmd, *targets_.mask.image, color, vk::ImageLayout::eUndefined, vk::ImageLayout::eGeneral,
               Stage::eAllCommands, {}, Stage::eComputeShader | Stage::eColorAttachmentOutput,
               Access::eShaderStorageWrite | Access::eColorAttachmentWrite);

  const vk::ClearValue zero(vk::ClearColorValue(std::array<float, 4>{0.0f, 0.0f, 0.0f, 0.0f}));
  const vk::ClearValue noHit(vk::ClearColorValue(std::array<uint32_t, 4>{~0u, 0u, 0u, 0u}));
  const std::array colors = {
      vk::RenderingAttachmentInfo(*targets_.position.view, vk::ImageLayout::eColorAttachmentOptimal, {}, {}, {},
                                  vk::AttachmentLoadOp::eClear, vk::AttachmentStoreOp::eStore, zero),
      vk::RenderingAttachmentInfo(*targets_.normal.view, vk::ImageLayout::eColorAttachmentOptimal, {}, {}, {},
                                  vk::AttachmentLoadOp::eClear, vk::AttachmentStoreOp::eStore, zero),
      vk::RenderingAttachmentInfo(*targets_.triangle.view, vk::ImageLayout::eColorAttachmentOptimal, {}, {}, {},
                                  vk::AttachmentLoadOp::eClear, vk::AttachmentStoreOp::eStore, noHit)};
  const vk::RenderingAttachmentInfo depth(*targets_.depthStencil.view, vk::ImageLayout::eDepthStencilAttachmentOptimal,
                                          {}, {}, {}, vk::AttachmentLoadOp::eClear, vk::AttachmentStoreOp::eStore,
                                          vk::ClearValue(vk::ClearDepthStencilValue(0.0f, 0)));
  const vk::Rect2D area({0, 0}, {targets_.width, targets_.height});
  cmd.beginRendering(vk::RenderingInfo({}, area, 1, 0, colors, &depth, &depth));
  cmd.setViewport(0, vk::Viewport(0.0f, 0.0f, float(targets_.width), float(targets_.height), 0.0f, 1.0f));
  cmd.setScissor(0, area);
  cmd.bindPipeline(vk::PipelineBindPoint::eGraphics, *pipeline_);
  cmd.bindDescriptorSets(vk::PipelineBindPoint::eGraphics, *layout_, 0, *descriptorSet_, {});
  cmd.pushConstants<ViewConstants>(*layout_, vk::ShaderStageFlagBits::eVertex | vk::ShaderStageFlagBits::eFragment, 0,
                                   view);
  if (planesFromVertices_) {
    if (scene_.triangleCount() > 0) cmd.draw(3 * scene_.triangleCount(), 1, 0, 0);
  } else {
    cmd.bindVertexBuffers(0, *scene_.positions().buffer, vk::DeviceSize(0));
    cmd.bindIndexBuffer(*scene_.triangles().buffer, 0, vk::IndexType::eUint32);
    if (scene_.triangleCount() > 0) cmd.drawIndexed(3 * scene_.triangleCount(), 1, 0, 0, 0);
  }
  cmd.endRendering();

  for (const Image* image : {&targets_.position, &targets_.normal, &targets_.triangle})
    imageBarrier(cmd, *image->image, color, vk::ImageLayout::eColorAttachmentOptimal, vk::ImageLayout::eGeneral,
                 Stage::eColorAttachmentOutput, Access::eColorAttachmentWrite,
                 Stage::eComputeShader | Stage::eFragmentShader | Stage::eCopy,
                 Access::eShaderStorageRead | Access::eTransferRead);
  memoryBarrier(cmd, Stage::eLateFragmentTests, Access::eDepthStencilAttachmentWrite,
                Stage::eEarlyFragmentTests | Stage::eLateFragmentTests,
                Access::eDepthStencilAttachmentRead | Access::eDepthStencilAttachmentWrite);
}

}  // namespace sombra::gpu
