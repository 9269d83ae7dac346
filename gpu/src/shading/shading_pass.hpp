#pragma once
// The last pass of every frame: ambient plus the Lambert term of every light under its shadow
// mask, into an RGBA8 image (parts in every light's shadow keep the ambient term alone).
#include <cstdint>
#include <vector>

#include "frame_inputs.hpp"
#include "gbuffer/gbuffer_pass.hpp"

namespace sombra::gpu {

class ShadingPass {
 public:
  // `scene` (the G-buffer pass's) and `gbuffer` must outlive this object. `shape`: a compute pass
  // in work groups of 64x1 or 8x8 pixels, or a fragment pass of one triangle over the image (the
  // image is the same bits every way).
  ShadingPass(const Context& context, const SceneResources& scene, const GBufferPass& gbuffer,
              FrameOptions::ShadingGroup shape);

  // Expects the G-buffer and every mask layer in GENERAL, written; leaves the shaded image in
  // GENERAL, written at writeStage() with writeAccess(). `lights` has one light per mask layer;
  // they are copied into the slot's part of a host-visible buffer, whose previous frame has
  // completed.
  void record(vk::CommandBuffer cmd, uint32_t slot, const std::vector<glm::vec4>& lights) const;

  // Where the pass reads the G-buffer, the masks and its buffers (compute or fragment shader), and
  // where and how it writes the shaded image (a storage write from the compute shader, or the
  // colour attachment output).
  vk::PipelineStageFlags2 readStage() const;
  vk::PipelineStageFlags2 writeStage() const;
  vk::AccessFlags2 writeAccess() const;

  const Image& shaded() const { return shaded_; }
  uint64_t memoryBytes() const { return shaded_.bytes + lights_.size; }

 private:
  const GBufferPass& gbuffer_;
  bool fragment_;      // FrameOptions::ShadingGroup::Fragment
  glm::uvec2 group_;   // the compute pass' work-group shape
  Image shaded_;
  Buffer lights_;  // kFramesInFlight x lightCount vec4
  vk::raii::DescriptorSetLayout setLayout_{nullptr};
  vk::raii::DescriptorPool pool_{nullptr};
  vk::raii::DescriptorSet set_{nullptr};
  vk::raii::PipelineLayout layout_{nullptr};
  vk::raii::Pipeline pipeline_{nullptr};
};

}  // namespace sombra::gpu
