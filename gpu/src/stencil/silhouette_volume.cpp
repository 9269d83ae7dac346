#include "stencil/silhouette_volume.hpp"

#include <algorithm>
#include <array>

#include "shaders.hpp"
#include "stencil/silhouette_volume_constants.h"
#include "sombra/gpu/stages.hpp"

namespace sombra::gpu {
namespace {

using Parameters = glsl::SilhouetteVolumeConstants;

}  // namespace

SilhouetteVolume::SilhouetteVolume(const Context& context, const ShadowVolumePass& volumes,
                                   const AdjacencyBuffers& adjacency)
    : volumes_(volumes), adjacency_(adjacency) {
  using Usage = vk::BufferUsageFlagBits;
  // |multiplicity| of an instance is at most its opposite count.
  copies_ = context.createBuffer(std::max<vk::DeviceSize>(adjacency.oppositeCount, 1) * sizeof(uint32_t),
                                 Usage::eStorageBuffer, Memory::DeviceLocal, "silhouette copies");
  command_ = context.createBuffer(sizeof(vk::DrawIndirectCommand),
                                  Usage::eStorageBuffer | Usage::eIndirectBuffer | Usage::eTransferDst, Memory::DeviceLocal);

  const auto& device = context.device();
  const auto vertex = vk::ShaderStageFlagBits::eVertex;
  std::array<vk::DescriptorSetLayoutBinding, 5> bindings;
  for (uint32_t i = 0; i < bindings.size(); ++i)
    bindings[i] = vk::DescriptorSetLayoutBinding(i, vk::DescriptorType::eStorageBuffer, 1, vertex);
  setLayout_ = vk::raii::DescriptorSetLayout(device, vk::DescriptorSetLayoutCreateInfo({}, bindings));
  const vk::DescriptorPoolSize poolSize(vk::DescriptorType::eStorageBuffer, uint32_t(bindings.size()));
  pool_ = vk::raii::DescriptorPool(
      device, vk::DescriptorPoolCreateInfo(vk::DescriptorPoolCreateFlagBits::eFreeDescriptorSet, 1, poolSize));
  set_ = std::move(vk::raii::DescriptorSets(device, vk::DescriptorSetAllocateInfo(*pool_, *setLayout_)).front());
  const std::array<const Buffer*, 5> buffers = {&copies_, &adjacency.instances, &adjacency.vertices, &adjacency.planes,
                                                &adjacency.sorted};
  std::array<vk::DescriptorBufferInfo, 5> infos;
  std::array<vk::WriteDescriptorSet, 5> writes;
  for (uint32_t i = 0; i < buffers.size(); ++i) {
    infos[i] = vk::DescriptorBufferInfo(*buffers[i]->buffer, 0, VK_WHOLE_SIZE);
    writes[i] = vk::WriteDescriptorSet(*set_, i, 0, vk::DescriptorType::eStorageBuffer, {}, infos[i]);
  }
  device.updateDescriptorSets(writes, {});
  sides_ = pipeline(context, shader_silhouette_sides_vert());
  caps_ = pipeline(context, shader_triangle_caps_vert());
}

SilhouetteVolume::Pipeline SilhouetteVolume::pipeline(const Context& context,
                                                      const std::vector<uint32_t>& vertexShader) const {
  Pipeline p;
  const vk::PushConstantRange push(vk::ShaderStageFlagBits::eVertex, 0, sizeof(Parameters));
  const vk::DescriptorSetLayout setLayout = *setLayout_;
  p.layout = vk::raii::PipelineLayout(context.device(), vk::PipelineLayoutCreateInfo({}, setLayout, push));
  VolumePipelineShaders shaders;
  shaders.stages = {{vk::ShaderStageFlagBits::eVertex, &vertexShader}};
  p.pipeline = volumes_.createPipeline(*p.layout, shaders);
  return p;
}

void SilhouetteVolume::recordReset(vk::CommandBuffer cmd) const {
  using Stage = vk::PipelineStageFlagBits2;
  using Access = vk::AccessFlagBits2;
  memoryBarrier(cmd, Stage::eDrawIndirect | Stage::eVertexShader, Access::eIndirectCommandRead | Access::eShaderStorageRead,
                Stage::eTransfer | Stage::eComputeShader, Access::eTransferWrite | Access::eShaderStorageWrite);
  cmd.updateBuffer<vk::DrawIndirectCommand>(*command_.buffer, 0, vk::DrawIndirectCommand(0, 1, 0, 0));
  memoryBarrier(cmd, Stage::eTransfer, Access::eTransferWrite, Stage::eComputeShader,
                Access::eShaderStorageRead | Access::eShaderStorageWrite);
}

void SilhouetteVolume::record(const FrameInputs& frame) const {
  const vk::CommandBuffer cmd = frame.cmd;
  using Stage = vk::PipelineStageFlagBits2;
  using Access = vk::AccessFlagBits2;
  memoryBarrier(cmd, Stage::eComputeShader, Access::eShaderStorageWrite, Stage::eDrawIndirect | Stage::eVertexShader,
                Access::eIndirectCommandRead | Access::eShaderStorageRead);
  const auto bind = [&](const Pipeline& p, uint32_t mode) {
    volumes_.bind(cmd, p.pipeline);
    cmd.bindDescriptorSets(vk::PipelineBindPoint::eGraphics, *p.layout, 0, *set_, {});
    cmd.pushConstants<Parameters>(*p.layout, vk::ShaderStageFlagBits::eVertex, 0,
                                  Parameters{frame.view.viewProjection, frame.light, mode, volumes_.sideClip(frame)});
  };
  const auto drawSides = [&] {
    bind(sides_, verticesPerCopy(frame.light));
    cmd.drawIndirect(*command_.buffer, 0, 1, sizeof(vk::DrawIndirectCommand));
  };
  const auto drawCaps = [&] {
    const uint32_t vertices = 3 * adjacency_.triangleCount;
    volumes_.beginVolumes(cmd, 0.0f, 0.0f);
    // A directional light's dark caps all collapse to its point at infinity; a point light's take
    // up to three triangles each (triangle_caps.vert.glsl).
    if (vertices > 0 && frame.light.w != 0.0f) {
      bind(caps_, 1);
      cmd.draw(3 * vertices, 1, 0, 0);
    }
    bind(caps_, 0);
    cmd.setDepthBias(ShadowVolumePass::capBiasConstant(), 0.0f, ShadowVolumePass::capBiasSlope());
    if (vertices > 0) cmd.draw(vertices, 1, 0, 0);
    volumes_.endVolumes(cmd);
    frame.mark(stage::kCaps);
  };
  volumes_.recordFrame(frame, drawSides, drawCaps);
}

}  // namespace sombra::gpu
