#include "shading/shading_pass.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <vector>

#include "compute_stage.hpp"
#include "shaders.hpp"
#include "sombra/image/shading.hpp"

namespace sombra::gpu {
namespace {

struct Parameters {
  glm::vec4 light;
  glm::vec4 background;
  float ambient;
};

uint32_t packLinear(const glm::vec3& color) {
  uint32_t packed = 0xff000000u;
  for (int c = 0; c < 3; ++c)
    packed |= uint32_t(std::lround(std::clamp(color[c], 0.0f, 1.0f) * 255.0f)) << (8 * c);
  return packed;
}

}  // namespace

ShadingPass::ShadingPass(const Context& context, const Scene& scene, const GBufferPass& gbuffer)
    : gbuffer_(gbuffer), light_(scene.light) {
  const auto& t = gbuffer.targets();
  shaded_ = context.createImage(t.width, t.height, vk::Format::eR8G8B8A8Unorm,
                                vk::ImageUsageFlagBits::eStorage | vk::ImageUsageFlagBits::eTransferSrc,
                                vk::ImageAspectFlagBits::eColor);
  std::vector<uint32_t> colors(scene.triangles.size(), packLinear(glm::vec3(0.8f)));
  for (const MeshRange& mesh : scene.meshes)
    std::fill_n(colors.begin() + mesh.firstTriangle, mesh.triangleCount, packLinear(mesh.baseColor));
  colors_ = uploadStorage(context, colors);

  const auto& device = context.device();
  const auto compute = vk::ShaderStageFlagBits::eCompute;
  std::array<vk::DescriptorSetLayoutBinding, 6> bindings;
  for (uint32_t i = 0; i < 5; ++i) bindings[i] = vk::DescriptorSetLayoutBinding(i, vk::DescriptorType::eStorageImage, 1, compute);
  bindings[5] = vk::DescriptorSetLayoutBinding(5, vk::DescriptorType::eStorageBuffer, 1, compute);
  setLayout_ = vk::raii::DescriptorSetLayout(device, vk::DescriptorSetLayoutCreateInfo({}, bindings));
  const std::array sizes = {vk::DescriptorPoolSize(vk::DescriptorType::eStorageImage, 5),
                            vk::DescriptorPoolSize(vk::DescriptorType::eStorageBuffer, 1)};
  pool_ = vk::raii::DescriptorPool(device,
                                   vk::DescriptorPoolCreateInfo(vk::DescriptorPoolCreateFlagBits::eFreeDescriptorSet, 1, sizes));
  set_ = std::move(vk::raii::DescriptorSets(device, vk::DescriptorSetAllocateInfo(*pool_, *setLayout_)).front());
  const std::array images = {
      vk::DescriptorImageInfo({}, *t.position.view, vk::ImageLayout::eGeneral),
      vk::DescriptorImageInfo({}, *t.normal.view, vk::ImageLayout::eGeneral),
      vk::DescriptorImageInfo({}, *t.triangle.view, vk::ImageLayout::eGeneral),
      vk::DescriptorImageInfo({}, *t.mask.view, vk::ImageLayout::eGeneral),
      vk::DescriptorImageInfo({}, *shaded_.view, vk::ImageLayout::eGeneral)};
  const vk::DescriptorBufferInfo colorInfo(*colors_.buffer, 0, VK_WHOLE_SIZE);
  std::array<vk::WriteDescriptorSet, 6> writes;
  for (uint32_t i = 0; i < 5; ++i) writes[i] = vk::WriteDescriptorSet(*set_, i, 0, vk::DescriptorType::eStorageImage, images[i]);
  writes[5] = vk::WriteDescriptorSet(*set_, 5, 0, vk::DescriptorType::eStorageBuffer, {}, colorInfo);
  device.updateDescriptorSets(writes, {});
  const vk::PushConstantRange push(compute, 0, sizeof(Parameters));
  const vk::DescriptorSetLayout setLayout = *setLayout_;
  layout_ = vk::raii::PipelineLayout(device, vk::PipelineLayoutCreateInfo({}, setLayout, push));
  const vk::raii::ShaderModule shader = context.shaderModule(shader_shading_comp());
  pipeline_ = vk::raii::Pipeline(
      device, nullptr,
      vk::ComputePipelineCreateInfo({}, vk::PipelineShaderStageCreateInfo({}, compute, *shader, "main"), *layout_));
  context.submitAndWait([&](vk::CommandBuffer cmd) {
    imageBarrier(cmd, *shaded_.image, vk::ImageAspectFlagBits::eColor, vk::ImageLayout::eUndefined,
                 vk::ImageLayout::eGeneral, vk::PipelineStageFlagBits2::eNone, {},
                 vk::PipelineStageFlagBits2::eComputeShader, vk::AccessFlagBits2::eShaderStorageWrite);
  });
}

void ShadingPass::record(vk::CommandBuffer cmd) const {
  using Stage = vk::PipelineStageFlagBits2;
  using Access = vk::AccessFlagBits2;
  // The mask is written by a compute shader or as a colour attachment; the previous frame's
  // read-back copy (if any) has read the shaded image.
  memoryBarrier(cmd, Stage::eComputeShader | Stage::eColorAttachmentOutput | Stage::eCopy,
                Access::eShaderStorageWrite | Access::eColorAttachmentWrite | Access::eTransferRead,
                Stage::eComputeShader, Access::eShaderStorageRead | Access::eShaderStorageWrite);
  const auto& t = gbuffer_.targets();
  cmd.bindPipeline(vk::PipelineBindPoint::eCompute, *pipeline_);
  cmd.bindDescriptorSets(vk::PipelineBindPoint::eCompute, *layout_, 0, *set_, {});
  cmd.pushConstants<Parameters>(*layout_, vk::ShaderStageFlagBits::eCompute, 0,
                                Parameters{light_, glm::vec4(kBackground, 1.0f), kAmbient});
  cmd.dispatch((t.width + 7) / 8, (t.height + 7) / 8, 1);
}

}  // namespace sombra::gpu
