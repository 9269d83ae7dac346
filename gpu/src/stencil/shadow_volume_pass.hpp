#pragma once
// The draw path every stencil shadow-volume method shares: z-fail (Carmack's reverse) counting of
// homogeneous volume triangles against the G-buffer depth, with two-sided stencil and depth clamp,
// then the stencil-to-mask pass.
#include <cstdint>

#include "gbuffer/gbuffer_pass.hpp"
#include "stage_timer.hpp"
#include "stencil/stencil_mask.hpp"
#include "view.hpp"

namespace sombra::gpu {

// Triangles of one kind in a vec4 vertex buffer: `count` of them from `firstTriangle`, or, when
// `indirect` is set, as many as the VkDrawIndirectCommand at `indirectOffset` of it says.
struct VolumeTriangles {
  vk::Buffer vertices;
  uint32_t firstTriangle = 0;
  uint32_t count = 0;
  vk::Buffer indirect;
  vk::DeviceSize indirectOffset = 0;

  static VolumeTriangles direct(vk::Buffer vertices, uint32_t firstTriangle, uint32_t count) {
    VolumeTriangles t;
    t.vertices = vertices;
    t.firstTriangle = firstTriangle;
    t.count = count;
    return t;
  }
  static VolumeTriangles fromIndirect(vk::Buffer vertices, vk::Buffer indirect, vk::DeviceSize offset) {
    VolumeTriangles t;
    t.vertices = vertices;
    t.indirect = indirect;
    t.indirectOffset = offset;
    return t;
  }
};

class ShadowVolumePass {
 public:
  // The G-buffer pass must outlive this object. Throws "<method> needs depthClamp" without it.
  ShadowVolumePass(const Context& context, const GBufferPass& gbuffer, const ViewConstants& view, const char* method);

  // Counts sides and dark caps unbiased, light caps pushed away from the camera, then writes the
  // mask; marks the stages "sides", "caps" and "mask".
  void record(vk::CommandBuffer cmd, uint32_t slot, StageTimer& timer, const VolumeTriangles& sides,
              const VolumeTriangles& darkCaps, const VolumeTriangles& lightCaps) const;

 private:
  const GBufferPass& gbuffer_;
  glm::mat4 viewProjection_;
  StencilMaskPass mask_;
  vk::raii::PipelineLayout layout_{nullptr};
  vk::raii::Pipeline pipeline_{nullptr};
};

}  // namespace sombra::gpu
