#include "methods/cssv/cssv_method.hpp"

#include <algorithm>
#include <array>
#include <stdexcept>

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

struct ComputeStage {
  vk::raii::DescriptorSetLayout setLayout{nullptr};
  vk::raii::DescriptorPool pool{nullptr};
  vk::raii::DescriptorSet set{nullptr};
  vk::raii::PipelineLayout layout{nullptr};
  vk::raii::Pipeline pipeline{nullptr};
};

// A compute pipeline whose set 0 binds `buffers` as storage buffers 0, 1, ...
template <size_t N>
ComputeStage computeStage(const Context& context, const std::vector<uint32_t>& spirv,
                          const std::array<const Buffer*, N>& buffers) {
  const auto& device = context.device();
  const auto compute = vk::ShaderStageFlagBits::eCompute;
  ComputeStage s;
  std::array<vk::DescriptorSetLayoutBinding, N> bindings;
  std::array<vk::DescriptorBufferInfo, N> infos;
  std::array<vk::WriteDescriptorSet, N> writes;
  for (uint32_t i = 0; i < N; ++i) bindings[i] = vk::DescriptorSetLayoutBinding(i, vk::DescriptorType::eStorageBuffer, 1, compute);
  s.setLayout = vk::raii::DescriptorSetLayout(device, vk::DescriptorSetLayoutCreateInfo({}, bindings));
  const vk::DescriptorPoolSize poolSize(vk::DescriptorType::eStorageBuffer, uint32_t(N));
  s.pool = vk::raii::DescriptorPool(
      device, vk::DescriptorPoolCreateInfo(vk::DescriptorPoolCreateFlagBits::eFreeDescriptorSet, 1, poolSize));
  s.set = std::move(vk::raii::DescriptorSets(device, vk::DescriptorSetAllocateInfo(*s.pool, *s.setLayout)).front());
  for (uint32_t i = 0; i < N; ++i) {
    infos[i] = vk::DescriptorBufferInfo(*buffers[i]->buffer, 0, VK_WHOLE_SIZE);
    writes[i] = vk::WriteDescriptorSet(*s.set, i, 0, vk::DescriptorType::eStorageBuffer, {}, infos[i]);
  }
  device.updateDescriptorSets(writes, {});
  const vk::PushConstantRange push(compute, 0, sizeof(Parameters));
  const vk::DescriptorSetLayout setLayout = *s.setLayout;
  s.layout = vk::raii::PipelineLayout(device, vk::PipelineLayoutCreateInfo({}, setLayout, push));
  const vk::raii::ShaderModule shader = context.shaderModule(spirv);
  s.pipeline = vk::raii::Pipeline(
      device, nullptr,
      vk::ComputePipelineCreateInfo({}, vk::PipelineShaderStageCreateInfo({}, compute, *shader, "main"), *s.layout));
  return s;
}

template <typename T>
Buffer upload(const Context& context, const std::vector<T>& values) {
  // A zero-sized buffer is invalid; an empty table gets one unused element.
  const std::vector<T> padded = values.empty() ? std::vector<T>(1) : values;
  return context.uploadBuffer(padded.data(), padded.size() * sizeof(T), vk::BufferUsageFlagBits::eStorageBuffer);
}

class CssvMethod final : public ShadowMethod {
 public:
  CssvMethod(const Context& context, const Scene& scene, const GBufferPass& gbuffer, const ViewConstants& view)
      : light_(scene.light), volumes_(context, gbuffer, view, "cssv") {
    if (!(light_.w >= 0.0f)) throw std::invalid_argument("method cssv: the light must have w >= 0");
    const EdgeAdjacency adjacency = buildAdjacency(scene);
    instanceCount_ = adjacency.instanceCount();
    triangleCount_ = uint32_t(adjacency.trianglePlanes.size());

    std::vector<glm::uvec4> instances(instanceCount_);
    for (uint32_t i = 0; i < instanceCount_; ++i) {
      const uint32_t e = adjacency.instanceEdge[i];
      const uint32_t first = adjacency.instanceFirstOpposite[i];
      instances[i] = {adjacency.edgeA[e], adjacency.edgeB[e], first, adjacency.instanceFirstOpposite[i + 1] - first};
    }
    std::vector<glm::ivec2> opposites(adjacency.oppositeTriangle.size());
    for (size_t k = 0; k < opposites.size(); ++k)
      opposites[k] = {int(adjacency.oppositeTriangle[k]), int(adjacency.oppositeOrder[k])};
    std::vector<glm::vec4> vertices;
    vertices.reserve(adjacency.vertices.size());
    for (const glm::vec3& v : adjacency.vertices) vertices.emplace_back(v, 1.0f);
    std::vector<glm::uvec4> sorted;
    sorted.reserve(triangleCount_);
    for (const glm::uvec3& s : adjacency.sortedTriangles) sorted.emplace_back(s, 0u);

    instances_ = upload(context, instances);
    opposites_ = upload(context, opposites);
    planes_ = upload(context, adjacency.trianglePlanes);
    vertices_ = upload(context, vertices);
    sorted_ = upload(context, sorted);

    using Usage = vk::BufferUsageFlagBits;
    const auto output = Usage::eStorageBuffer | Usage::eVertexBuffer;
    // |multiplicity| of an instance is at most its opposite count; a copy is at most 6 vertices.
    const vk::DeviceSize copies = std::max<size_t>(opposites.size(), 1);
    sides_ = context.createBuffer(6 * copies * sizeof(glm::vec4), output, Memory::DeviceLocal);
    const vk::DeviceSize caps = 3 * vk::DeviceSize(std::max(triangleCount_, 1u)) * sizeof(glm::vec4);
    darkCaps_ = context.createBuffer(caps, output, Memory::DeviceLocal);
    lightCaps_ = context.createBuffer(caps, output, Memory::DeviceLocal);
    commands_ = context.createBuffer(3 * sizeof(vk::DrawIndirectCommand),
                                     Usage::eStorageBuffer | Usage::eIndirectBuffer | Usage::eTransferDst,
                                     Memory::DeviceLocal);

    silhouette_ = computeStage<6>(context, shader_cssv_silhouette_comp(),
                                  {&instances_, &opposites_, &planes_, &vertices_, &commands_, &sides_});
    caps_ = computeStage<6>(context, shader_cssv_caps_comp(),
                            {&sorted_, &planes_, &vertices_, &commands_, &darkCaps_, &lightCaps_});
  }

  void record(vk::CommandBuffer cmd, uint32_t slot, StageTimer& timer) override {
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

    dispatch(cmd, silhouette_, instanceCount_);
    timer.mark(cmd, slot, "silhouette");
    dispatch(cmd, caps_, triangleCount_);
    timer.mark(cmd, slot, "cap_geometry");
    memoryBarrier(cmd, Stage::eComputeShader, Access::eShaderStorageWrite,
                  Stage::eDrawIndirect | Stage::eVertexAttributeInput,
                  Access::eIndirectCommandRead | Access::eVertexAttributeRead);
    const vk::Buffer commandBuffer = *commands_.buffer;
    volumes_.record(cmd, slot, timer, VolumeTriangles::fromIndirect(*sides_.buffer, commandBuffer, kSidesCommand),
                    VolumeTriangles::fromIndirect(*darkCaps_.buffer, commandBuffer, kDarkCapsCommand),
                    VolumeTriangles::fromIndirect(*lightCaps_.buffer, commandBuffer, kLightCapsCommand));
  }

  uint64_t memoryBytes() const override {
    uint64_t bytes = 0;
    for (const Buffer* b : {&instances_, &opposites_, &planes_, &vertices_, &sorted_, &sides_, &darkCaps_, &lightCaps_,
                            &commands_})
      bytes += b->size;
    return bytes;
  }

 private:
  void dispatch(vk::CommandBuffer cmd, const ComputeStage& stage, uint32_t count) const {
    if (count == 0) return;
    cmd.bindPipeline(vk::PipelineBindPoint::eCompute, *stage.pipeline);
    cmd.bindDescriptorSets(vk::PipelineBindPoint::eCompute, *stage.layout, 0, *stage.set, {});
    cmd.pushConstants<Parameters>(*stage.layout, vk::ShaderStageFlagBits::eCompute, 0, Parameters{light_, count});
    cmd.dispatch((count + 63) / 64, 1, 1);
  }

  glm::vec4 light_;
  ShadowVolumePass volumes_;
  uint32_t instanceCount_ = 0;
  uint32_t triangleCount_ = 0;
  Buffer instances_, opposites_, planes_, vertices_, sorted_;  // the adjacency, uploaded once
  Buffer sides_, darkCaps_, lightCaps_, commands_;             // rewritten every frame
  ComputeStage silhouette_;
  ComputeStage caps_;
};

}  // namespace

std::unique_ptr<ShadowMethod> createCssvMethod(const Context& context, const Scene& scene, const GBufferPass& gbuffer,
                                               const ViewConstants& view) {
  return std::make_unique<CssvMethod>(context, scene, gbuffer, view);
}

}  // namespace sombra::gpu
