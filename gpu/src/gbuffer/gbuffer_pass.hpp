#pragma once
// The G-buffer every method shades from, the shadow mask it writes, and the pass that fills them.
#include <cstdint>

#include "context.hpp"
#include "sombra/scene/scene.hpp"
#include "view.hpp"

namespace sombra::gpu {

struct GBufferTargets {
  uint32_t width = 0;
  uint32_t height = 0;
  Image position;      // RGBA32F world position (w = 1; 0 on the background)
  Image normal;        // RGBA32F unit normal facing the camera
  Image triangle;      // R32_UINT scene triangle index, ~0u on the background
  Image depthStencil;  // reversed depth (cleared to 0) and stencil (cleared to 0); view: both aspects
  Image mask;          // R8_UNORM, 1 lit, 0 shadow, written by the methods (storage or attachment)

  uint64_t bytes() const { return position.bytes + normal.bytes + triangle.bytes + depthStencil.bytes + mask.bytes; }
};

class GBufferPass {
 public:
  // Uploads the scene's positions and triangles; the targets are width x height.
  GBufferPass(const Context& context, const Scene& scene, uint32_t width, uint32_t height);

  // Records the pass with `view`. Afterwards the colour images are in GENERAL, visible to compute
  // shaders, and depth-stencil in DEPTH_STENCIL_ATTACHMENT_OPTIMAL, visible to later depth tests;
  // the mask is in GENERAL with undefined contents.
  void record(vk::CommandBuffer cmd, const ViewConstants& view) const;

  const GBufferTargets& targets() const { return targets_; }
  const Buffer& positions() const { return positions_; }
  const Buffer& triangles() const { return triangles_; }
  uint64_t sceneBytes() const { return positions_.size + triangles_.size; }
  uint32_t indexCount() const { return indexCount_; }

 private:
  GBufferTargets targets_;
  Buffer positions_;
  Buffer triangles_;
  uint32_t indexCount_ = 0;
  vk::raii::DescriptorSetLayout setLayout_{nullptr};
  vk::raii::DescriptorPool descriptorPool_{nullptr};
  vk::raii::DescriptorSet descriptorSet_{nullptr};
  vk::raii::PipelineLayout layout_{nullptr};
  vk::raii::Pipeline pipeline_{nullptr};
};

}  // namespace sombra::gpu
