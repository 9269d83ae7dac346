#pragma once
// The last pass of every frame: Lambert + ambient shading of the G-buffer under the shadow mask
// into an RGBA8 image (shadowed parts keep the ambient term).
#include <cstdint>

#include "gbuffer/gbuffer_pass.hpp"

namespace sombra::gpu {

class ShadingPass {
 public:
  // Uploads the base colour of every triangle of `scene`, the one the G-buffer pass was made from,
  // which must outlive this object.
  ShadingPass(const Context& context, const Scene& scene, const GBufferPass& gbuffer);

  // Expects the G-buffer and the mask in GENERAL, written; leaves the shaded image in GENERAL.
  void record(vk::CommandBuffer cmd) const;

  const Image& shaded() const { return shaded_; }
  uint64_t memoryBytes() const { return shaded_.bytes + colors_.size; }

 private:
  const GBufferPass& gbuffer_;
  glm::vec4 light_;
  Image shaded_;
  Buffer colors_;
  vk::raii::DescriptorSetLayout setLayout_{nullptr};
  vk::raii::DescriptorPool pool_{nullptr};
  vk::raii::DescriptorSet set_{nullptr};
  vk::raii::PipelineLayout layout_{nullptr};
  vk::raii::Pipeline pipeline_{nullptr};
};

}  // namespace sombra::gpu
