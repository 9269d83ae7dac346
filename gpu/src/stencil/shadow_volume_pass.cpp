#include "stencil/shadow_volume_pass.hpp"

#include <algorithm>
#include <array>
#include <functional>
#include <stdexcept>

#include "sombra/util/check.hpp"

#include "compute_stage.hpp"
#include "shaders.hpp"
#include "sombra/gpu/stages.hpp"

namespace sombra::gpu {
namespace {

// Light caps lie on the surfaces they cap, but their corners come in another order than the
// G-buffer's, so their interpolated depth can differ from it by a rounding. A lit sample on a
// light-facing triangle must see its own cap fail the depth test (z-fail counts that entry, which
// cancels the exit through the dark cap), so caps are pushed away from the camera by a few
// depth units (reversed depth: negative bias).
constexpr float kCapBiasConstant = -8.0f;
constexpr float kCapBiasSlope = -1.0f;

struct CountParameters {
  glm::vec4 light;
  glm::vec4 camera;
  uint32_t triangles;
  uint32_t finish;
};

// The camera count buffer: crossings, 3 unused words, then the increments' draw command.
constexpr vk::DeviceSize kIncrementCommand = 4 * sizeof(uint32_t);

// Every rendering instance of the pass reads and writes the stencil (tests and operations run in
// both fragment-test stages), and so did the one before it: the G-buffer, another instance, or the
// previous light's mask pass.
void depthStencilBarrier(vk::CommandBuffer cmd) {
  using Stage = vk::PipelineStageFlagBits2;
  using Access = vk::AccessFlagBits2;
  const auto tests = Stage::eEarlyFragmentTests | Stage::eLateFragmentTests;
  memoryBarrier(cmd, tests, Access::eDepthStencilAttachmentWrite, tests,
                Access::eDepthStencilAttachmentRead | Access::eDepthStencilAttachmentWrite);
}

void draw(vk::CommandBuffer cmd, const VolumeTriangles& triangles) {
  if (triangles.indirect) {
    cmd.bindVertexBuffers(0, triangles.vertices, vk::DeviceSize(0));
    cmd.drawIndirect(triangles.indirect, triangles.indirectOffset, 1, sizeof(vk::DrawIndirectCommand));
  } else if (triangles.count > 0) {
    cmd.bindVertexBuffers(0, triangles.vertices, vk::DeviceSize(0));
    cmd.draw(3 * triangles.count, 1, 3 * triangles.firstTriangle, 0);
  }
}

// Stencil operations of the counting: z-fail counts the faces behind the visible surface
// (reversed depth: depth test fails), z-pass those in front (it passes). Triangles are wound
// outwards, so behind the sample a back face is an exit (+1) and a front face an entry (-1);
// in front of it the other way round.
vk::PipelineDepthStencilStateCreateInfo countingState(StencilCounting counting) {
  using Op = vk::StencilOp;
  const bool zFail = counting == StencilCounting::ZFail;
  const auto ops = [&](Op op) {
    return vk::StencilOpState(Op::eKeep, zFail ? Op::eKeep : op, zFail ? op : Op::eKeep, vk::CompareOp::eAlways, 0xff,
                              0xff, 0);
  };
  const vk::StencilOpState front = ops(zFail ? Op::eDecrementAndWrap : Op::eIncrementAndWrap);
  const vk::StencilOpState back = ops(zFail ? Op::eIncrementAndWrap : Op::eDecrementAndWrap);
  return vk::PipelineDepthStencilStateCreateInfo({}, true, false, vk::CompareOp::eGreater, false, true, front, back);
}

}  // namespace

ShadowVolumePass::ShadowVolumePass(const Context& context, const GBufferPass& gbuffer, const AdjacencyBuffers* adjacency,
                                   StencilCounting counting)
    : context_(context), gbuffer_(gbuffer), counting_(counting), mask_(context, gbuffer) {
  SOMBRA_CHECK(context.features().depthClamp);
  const auto& device = context.device();
  const vk::PushConstantRange push(vk::ShaderStageFlagBits::eVertex, 0, sizeof(glm::mat4));
  layout_ = vk::raii::PipelineLayout(device, vk::PipelineLayoutCreateInfo({}, {}, push));
  VolumePipelineShaders shaders;
  shaders.stages = {{vk::ShaderStageFlagBits::eVertex, &shader_shadow_volume_vert()}};
  const vk::VertexInputBindingDescription binding(0, sizeof(glm::vec4));
  const vk::VertexInputAttributeDescription attribute(0, 0, vk::Format::eR32G32B32A32Sfloat, 0);
  shaders.vertexInput = vk::PipelineVertexInputStateCreateInfo({}, binding, attribute);
  pipeline_ = createPipeline(*layout_, shaders);

  if (counting_ != StencilCounting::ZPass) return;
  SOMBRA_CHECK(adjacency != nullptr);
  triangleCount_ = adjacency->triangleCount;
  count_ = context.createBuffer(8 * sizeof(uint32_t),
                                vk::BufferUsageFlagBits::eStorageBuffer | vk::BufferUsageFlagBits::eIndirectBuffer |
                                    vk::BufferUsageFlagBits::eTransferDst,
                                Memory::DeviceLocal);
  ComputeStage stage = computeStage<4>(context, shader_camera_count_comp(),
                                       {&adjacency->sorted, &adjacency->planes, &adjacency->vertices, &count_},
                                       sizeof(CountParameters));
  countSetLayout_ = std::move(stage.setLayout);
  countPool_ = std::move(stage.pool);
  countSet_ = std::move(stage.set);
  countLayout_ = std::move(stage.layout);
  countPipeline_ = std::move(stage.pipeline);

  // Every pixel's stencil gets 1 per instance, with no depth test.
  incrementLayout_ = vk::raii::PipelineLayout(device, vk::PipelineLayoutCreateInfo());
  const vk::raii::ShaderModule incrementVertex = context.shaderModule(shader_stencil_increment_vert());
  const vk::raii::ShaderModule fragment = context.shaderModule(shader_shadow_volume_frag());
  const std::array incrementStages = {
      vk::PipelineShaderStageCreateInfo({}, vk::ShaderStageFlagBits::eVertex, *incrementVertex, "main"),
      vk::PipelineShaderStageCreateInfo({}, vk::ShaderStageFlagBits::eFragment, *fragment, "main")};
  const vk::PipelineVertexInputStateCreateInfo noInput;
  const vk::PipelineInputAssemblyStateCreateInfo assembly({}, vk::PrimitiveTopology::eTriangleList);
  const vk::PipelineViewportStateCreateInfo viewport({}, 1, nullptr, 1, nullptr);
  const vk::PipelineRasterizationStateCreateInfo raster({}, false, false, vk::PolygonMode::eFill,
                                                        vk::CullModeFlagBits::eNone, vk::FrontFace::eCounterClockwise,
                                                        false, 0.0f, 0.0f, 0.0f, 1.0f);
  const vk::PipelineMultisampleStateCreateInfo multisample({}, vk::SampleCountFlagBits::e1);
  const vk::StencilOpState add(vk::StencilOp::eKeep, vk::StencilOp::eIncrementAndWrap, vk::StencilOp::eKeep,
                               vk::CompareOp::eAlways, 0xff, 0xff, 0);
  const vk::PipelineDepthStencilStateCreateInfo depth({}, false, false, vk::CompareOp::eAlways, false, true, add, add);
  const vk::PipelineColorBlendStateCreateInfo blend({}, false, {}, {});
  const std::array dynamic = {vk::DynamicState::eViewport, vk::DynamicState::eScissor};
  const vk::PipelineDynamicStateCreateInfo dynamicState({}, dynamic);
  const vk::Format format = context.features().depthStencilFormat;
  const vk::PipelineRenderingCreateInfo rendering(0, {}, format, format);
  vk::GraphicsPipelineCreateInfo info({}, incrementStages, &noInput, &assembly, nullptr, &viewport, &raster,
                                      &multisample, &depth, &blend, &dynamicState, *incrementLayout_);
  info.pNext = &rendering;
  incrementPipeline_ = vk::raii::Pipeline(device, nullptr, info);
}

vk::raii::Pipeline ShadowVolumePass::createPipeline(vk::PipelineLayout layout,
                                                    const VolumePipelineShaders& shaders) const {
  // Volume fragments only run the depth test and the stencil operations; unless the method writes
  // their depth, an empty fragment stage keeps every rasterizer running them.
  std::vector<VolumePipelineShaders::Stage> shaderStages = shaders.stages;
  if (std::none_of(shaderStages.begin(), shaderStages.end(),
                   [](const auto& s) { return s.stage == vk::ShaderStageFlagBits::eFragment; }))
    shaderStages.push_back({vk::ShaderStageFlagBits::eFragment, &shader_shadow_volume_frag()});
  std::vector<vk::raii::ShaderModule> modules;
  std::vector<vk::PipelineShaderStageCreateInfo> stages;
  for (const VolumePipelineShaders::Stage& s : shaderStages) {
    modules.push_back(context_.shaderModule(*s.spirv));
    stages.emplace_back(vk::PipelineShaderStageCreateFlags(), s.stage, *modules.back(), "main");
  }
  const vk::PipelineInputAssemblyStateCreateInfo assembly({}, shaders.topology);
  const vk::PipelineTessellationStateCreateInfo tessellation({}, shaders.patchControlPoints);
  const vk::PipelineViewportStateCreateInfo viewport({}, 1, nullptr, 1, nullptr);
  // Depth clamp instead of clipping: dark caps at infinity (depth 0) and volume parts in front
  // of the near plane still count.
  const vk::PipelineRasterizationStateCreateInfo raster({}, true, false, vk::PolygonMode::eFill,
                                                        vk::CullModeFlagBits::eNone, vk::FrontFace::eCounterClockwise,
                                                        true, 0.0f, 0.0f, 0.0f, 1.0f);
  const vk::PipelineMultisampleStateCreateInfo multisample({}, vk::SampleCountFlagBits::e1);
  const vk::PipelineDepthStencilStateCreateInfo depth = countingState(counting_);
  const vk::PipelineColorBlendStateCreateInfo blend({}, false, {}, {});
  const std::array dynamic = {vk::DynamicState::eViewport, vk::DynamicState::eScissor, vk::DynamicState::eDepthBias};
  const vk::PipelineDynamicStateCreateInfo dynamicState({}, dynamic);
  const vk::Format format = context_.features().depthStencilFormat;
  const vk::PipelineRenderingCreateInfo rendering(0, {}, format, format);
  vk::GraphicsPipelineCreateInfo info({}, stages, &shaders.vertexInput, &assembly,
                                      shaders.patchControlPoints > 0 ? &tessellation : nullptr, &viewport, &raster,
                                      &multisample, &depth, &blend, &dynamicState, layout);
  info.pNext = &rendering;
  return vk::raii::Pipeline(context_.device(), nullptr, info);
}

float ShadowVolumePass::capBiasConstant() { return kCapBiasConstant; }
float ShadowVolumePass::capBiasSlope() { return kCapBiasSlope; }

void ShadowVolumePass::recordCameraCount(const FrameInputs& frame) const {
  const vk::CommandBuffer cmd = frame.cmd;
  using Stage = vk::PipelineStageFlagBits2;
  using Access = vk::AccessFlagBits2;
  // The previous frame's increments have read the command before it is reset.
  memoryBarrier(cmd, Stage::eDrawIndirect, Access::eIndirectCommandRead, Stage::eTransfer, Access::eTransferWrite);
  const std::array<uint32_t, 8> reset = {0, 0, 0, 0, 3, 0, 0, 0};
  cmd.updateBuffer<uint32_t>(*count_.buffer, 0, reset);
  memoryBarrier(cmd, Stage::eTransfer, Access::eTransferWrite, Stage::eComputeShader,
                Access::eShaderStorageRead | Access::eShaderStorageWrite);
  cmd.bindPipeline(vk::PipelineBindPoint::eCompute, *countPipeline_);
  cmd.bindDescriptorSets(vk::PipelineBindPoint::eCompute, *countLayout_, 0, *countSet_, {});
  const glm::vec4 camera(glm::vec3(frame.view.origin), 1.0f);
  if (triangleCount_ > 0) {
    cmd.pushConstants<CountParameters>(*countLayout_, vk::ShaderStageFlagBits::eCompute, 0,
                                       CountParameters{frame.light, camera, triangleCount_, 0});
    ComputeStage::dispatchRows(cmd, (triangleCount_ + 63) / 64);
  }
  memoryBarrier(cmd, Stage::eComputeShader, Access::eShaderStorageWrite, Stage::eComputeShader,
                Access::eShaderStorageRead | Access::eShaderStorageWrite);
  cmd.pushConstants<CountParameters>(*countLayout_, vk::ShaderStageFlagBits::eCompute, 0,
                                     CountParameters{frame.light, camera, triangleCount_, 1});
  cmd.dispatch(1, 1, 1);
  memoryBarrier(cmd, Stage::eComputeShader, Access::eShaderStorageWrite, Stage::eDrawIndirect,
                Access::eIndirectCommandRead);
  frame.mark(stage::kCameraCount);
}

void ShadowVolumePass::beginRendering(vk::CommandBuffer cmd, bool clearStencil) const {
  depthStencilBarrier(cmd);
  const auto& t = gbuffer_.targets();
  const vk::RenderingAttachmentInfo depth(*t.depthStencil.view, vk::ImageLayout::eDepthStencilAttachmentOptimal, {}, {},
                                          {}, vk::AttachmentLoadOp::eLoad, vk::AttachmentStoreOp::eStore);
  const vk::RenderingAttachmentInfo stencil(*t.depthStencil.view, vk::ImageLayout::eDepthStencilAttachmentOptimal, {},
                                            {}, {}, clearStencil ? vk::AttachmentLoadOp::eClear : vk::AttachmentLoadOp::eLoad,
                                            vk::AttachmentStoreOp::eStore,
                                            vk::ClearValue(vk::ClearDepthStencilValue(0.0f, 0)));
  const vk::Rect2D area({0, 0}, {t.width, t.height});
  // Set one by one: the constructor taking an empty colour list would bind these as colours.
  cmd.beginRendering(vk::RenderingInfo().setRenderArea(area).setLayerCount(1).setPDepthAttachment(&depth)
                         .setPStencilAttachment(&stencil));
  cmd.setViewport(0, vk::Viewport(0.0f, 0.0f, float(t.width), float(t.height), 0.0f, 1.0f));
  cmd.setScissor(0, area);
}

void ShadowVolumePass::beginVolumes(vk::CommandBuffer cmd, float biasConstant, float biasSlope) const {
  beginRendering(cmd, false);
  cmd.setDepthBias(biasConstant, 0.0f, biasSlope);
}

void ShadowVolumePass::endVolumes(vk::CommandBuffer cmd) const { cmd.endRendering(); }

void ShadowVolumePass::recordMask(const FrameInputs& frame) const {
  if (counting_ == StencilCounting::ZPass) {
    beginRendering(frame.cmd, false);
    frame.cmd.bindPipeline(vk::PipelineBindPoint::eGraphics, *incrementPipeline_);
    frame.cmd.drawIndirect(*count_.buffer, kIncrementCommand, 1, sizeof(vk::DrawIndirectCommand));
    endVolumes(frame.cmd);
  }
  depthStencilBarrier(frame.cmd);
  mask_.record(frame.cmd, frame.lightIndex);
  frame.mark(stage::kMask);
}

void ShadowVolumePass::recordFrame(const FrameInputs& frame, const std::function<void()>& drawSides,
                                   const std::function<void()>& drawCaps) const {
  if (counting_ == StencilCounting::ZPass) recordCameraCount(frame);
  // Caps get rendering instances of their own, so that the stages can be timed apart (no
  // timestamps inside dynamic rendering on every device).
  beginRendering(frame.cmd, true);
  frame.cmd.setDepthBias(0.0f, 0.0f, 0.0f);
  drawSides();
  endVolumes(frame.cmd);
  frame.mark(stage::kSides);
  if (needsCaps() && drawCaps) drawCaps();
  recordMask(frame);
}

void ShadowVolumePass::record(const FrameInputs& frame, const VolumeTriangles& sides, const VolumeTriangles& darkCaps,
                              const VolumeTriangles& lightCaps) const {
  const vk::CommandBuffer cmd = frame.cmd;
  const auto bind = [&] {
    cmd.bindPipeline(vk::PipelineBindPoint::eGraphics, *pipeline_);
    cmd.pushConstants<glm::mat4>(*layout_, vk::ShaderStageFlagBits::eVertex, 0, frame.view.viewProjection);
  };
  const auto drawSides = [&] {
    bind();
    draw(cmd, sides);
  };
  const auto drawCaps = [&] {
    beginVolumes(cmd, 0.0f, 0.0f);
    bind();
    draw(cmd, darkCaps);
    cmd.setDepthBias(kCapBiasConstant, 0.0f, kCapBiasSlope);
    draw(cmd, lightCaps);
    endVolumes(cmd);
    frame.mark(stage::kCaps);
  };
  recordFrame(frame, drawSides, drawCaps);
}

}  // namespace sombra::gpu
