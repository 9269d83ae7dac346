#include "methods/cssv/cssv_method.hpp"

#include <algorithm>
#include <array>
#include <stdexcept>

#include "adjacency_buffers.hpp"
#include "compute_stage.hpp"
#include "shaders.hpp"
#include "sombra/topology/adjacency.hpp"
#include "stencil/shadow_volume_pass.hpp"

namespace sombra::gpu {
namespace {

struct Parameters {
  glm::vec4 light;
  uint32_t count;
};

// Indirect draws in the command buffer: sides, dark caps, light caps.
constexpr vk::DeviceSize kSidesCommand = 0;
constexpr vk::DeviceSize kDarkCapsCommand = sizeof(vk::DrawIndirectCommand);
constexpr vk::DeviceSize kLightCapsCommand = 2 * sizeof(vk::DrawIndirectCommand);

class CssvMethod final : public ShadowMethod {
 public:
  CssvMethod(const Context& context, const Scene& scene, const GBufferPass& gbuffer, StencilCounting counting)
      : light_(scene.light), adjacency_(context, buildAdjacency(scene)),
        volumes_(context, gbuffer, &adjacency_, light_, counting, "cssv") {
    if (!(light_.w >= 0.0f)) throw std::invalid_argument("method cssv: the light must have w >= 0");
    using Usage = vk::BufferUsageFlagBits;
    const auto output = Usage::eStorageBuffer | Usage::eVertexBuffer;
    // |multiplicity| of an instance is at most its opposite count; a copy is at most 6 vertices.
    const vk::DeviceSize copies = std::max<uint32_t>(adjacency_.oppositeCount, 1);
    sides_ = context.createBuffer(6 * copies * sizeof(glm::vec4), output, Memory::DeviceLocal);
    // Z-pass draws no caps.
    const vk::DeviceSize caps =
        3 * vk::DeviceSize(volumes_.needsCaps() ? std::max(adjacency_.triangleCount, 1u) : 1u) * sizeof(glm::vec4);
    darkCaps_ = context.createBuffer(caps, output, Memory::DeviceLocal);
    lightCaps_ = context.createBuffer(caps, output, Memory::DeviceLocal);
    commands_ = context.createBuffer(3 * sizeof(vk::DrawIndirectCommand),
                                     Usage::eStorageBuffer | Usage::eIndirectBuffer | Usage::eTransferDst,
                                     Memory::DeviceLocal);

    const AdjacencyBuffers& a = adjacency_;
    silhouette_ = computeStage<6>(context, shader_cssv_silhouette_comp(),
                                  {&a.instances, &a.opposites, &a.planes, &a.vertices, &commands_, &sides_},
                                  sizeof(Parameters));
    caps_ = computeStage<6>(context, shader_cssv_caps_comp(),
                            {&a.sorted, &a.planes, &a.vertices, &commands_, &darkCaps_, &lightCaps_}, sizeof(Parameters));
  }

  void record(vk::CommandBuffer cmd, uint32_t slot, StageTimer& timer, const ViewConstants& view) override {
    using Stage = vk::PipelineStageFlagBits2;
    using Access = vk::AccessFlagBits2;
    // The previous frame's draws have read the geometry and counts before they are rewritten.
    memoryBarrier(cmd, Stage::eDrawIndirect | Stage::eVertexAttributeInput,
                  Access::eIndirectCommandRead | Access::eVertexAttributeRead, Stage::eTransfer | Stage::eComputeShader,
                  Access::eTransferWrite | Access::eShaderStorageWrite);
    const vk::DrawIndirectCommand empty(0, 1, 0, 0);
    const std::array<vk::DrawIndirectCommand, 3> commands = {empty, empty, empty};
    cmd.updateBuffer<vk::DrawIndirectCommand>(*commands_.buffer, 0, commands);
    memoryBarrier(cmd, Stage::eTransfer, Access::eTransferWrite, Stage::eComputeShader,
                  Access::eShaderStorageRead | Access::eShaderStorageWrite);

    dispatch(cmd, silhouette_, adjacency_.instanceCount);
    timer.mark(cmd, slot, "silhouette");
    if (volumes_.needsCaps()) {
      dispatch(cmd, caps_, adjacency_.triangleCount);
      timer.mark(cmd, slot, "cap_geometry");
    }
    memoryBarrier(cmd, Stage::eComputeShader, Access::eShaderStorageWrite,
                  Stage::eDrawIndirect | Stage::eVertexAttributeInput,
                  Access::eIndirectCommandRead | Access::eVertexAttributeRead);
    const vk::Buffer commandBuffer = *commands_.buffer;
    volumes_.record(cmd, slot, timer, view, VolumeTriangles::fromIndirect(*sides_.buffer, commandBuffer, kSidesCommand),
                    VolumeTriangles::fromIndirect(*darkCaps_.buffer, commandBuffer, kDarkCapsCommand),
                    VolumeTriangles::fromIndirect(*lightCaps_.buffer, commandBuffer, kLightCapsCommand));
  }

  uint64_t memoryBytes() const override {
    uint64_t bytes = adjacency_.bytes() + volumes_.memoryBytes();
    for (const Buffer* b : {&sides_, &darkCaps_, &lightCaps_, &commands_}) bytes += b->size;
    return bytes;
  }

 private:
  void dispatch(vk::CommandBuffer cmd, const ComputeStage& stage, uint32_t count) const {
    if (count > 0) stage.dispatch(cmd, Parameters{light_, count}, (count + 63) / 64);
  }

  glm::vec4 light_;
  AdjacencyBuffers adjacency_;
  ShadowVolumePass volumes_;
  Buffer sides_, darkCaps_, lightCaps_, commands_;             // rewritten every frame
  ComputeStage silhouette_;
  ComputeStage caps_;
};

}  // namespace

std::unique_ptr<ShadowMethod> createCssvMethod(const Context& context, const Scene& scene, const GBufferPass& gbuffer,
                                               StencilCounting counting) {
  return std::make_unique<CssvMethod>(context, scene, gbuffer, counting);
}

}  // namespace sombra::gpu
