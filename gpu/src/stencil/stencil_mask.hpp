#pragma once
// The last stage of every stencil method: shadow mask = (stencil == 0) on surface samples, by a
// fullscreen pass whose stencil test lets through the non-zero counts.
#include <cstdint>

#include "gbuffer/gbuffer_pass.hpp"

namespace sombra::gpu {

class StencilMaskPass {
 public:
  // The pass must outlive this object.
  StencilMaskPass(const Context& context, const GBufferPass& gbuffer);

  // Expects the stencil in DEPTH_STENCIL_ATTACHMENT_OPTIMAL, its writes visible to the fragment
  // tests, and the mask in GENERAL; writes all of mask layer `layer`.
  void record(vk::CommandBuffer cmd, uint32_t layer) const;

 private:
  const GBufferPass& gbuffer_;
  vk::raii::DescriptorSetLayout setLayout_{nullptr};
  vk::raii::DescriptorPool pool_{nullptr};
  vk::raii::DescriptorSet descriptorSet_{nullptr};
  vk::raii::PipelineLayout layout_{nullptr};
  vk::raii::Pipeline pipeline_{nullptr};
};

}  // namespace sombra::gpu
