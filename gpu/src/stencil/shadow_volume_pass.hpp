#pragma once
// The draw path every stencil shadow-volume method shares: counting of homogeneous volume faces
// against the G-buffer depth with two-sided stencil and depth clamp, z-fail (Carmack's reverse,
// Alg. 3: sides and both caps) or z-pass (Heidmann, Alg. 1: sides only, plus the camera's own
// count), then the stencil-to-mask pass.
#include <cstdint>
#include <functional>
#include <vector>

#include "adjacency_buffers.hpp"
#include "frame_inputs.hpp"
#include "gbuffer/gbuffer_pass.hpp"
#include "stencil/stencil_mask.hpp"

namespace sombra::gpu {

enum class StencilCounting { ZFail, ZPass };

inline StencilCounting stencilCounting(const MethodOptions& options) {
  return options.zPass ? StencilCounting::ZPass : StencilCounting::ZFail;
}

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

// The shader stages and input of a pipeline that draws volume faces; the rest of its state
// (an empty fragment stage unless one is given, depth clamp, no culling, stencil operations of
// the counting, dynamic viewport, scissor and depth bias) is the pass's.
struct VolumePipelineShaders {
  struct Stage {
    vk::ShaderStageFlagBits stage;
    const std::vector<uint32_t>* spirv;  // entry point main
  };
  std::vector<Stage> stages;  // vertex to geometry or tessellation evaluation, optionally fragment
  vk::PipelineVertexInputStateCreateInfo vertexInput;
  vk::PrimitiveTopology topology = vk::PrimitiveTopology::eTriangleList;
  uint32_t patchControlPoints = 0;  // > 0 with tessellation stages
};

class ShadowVolumePass {
 public:
  // The G-buffer pass and, for z-pass, `adjacency` (whose welded triangles and planes give the
  // camera's count; may be null under z-fail) must outlive this object. The device has depthClamp
  // (every stencil method's traits require it).
  ShadowVolumePass(const Context& context, const GBufferPass& gbuffer, const AdjacencyBuffers* adjacency,
                   StencilCounting counting);

  StencilCounting counting() const { return counting_; }
  // Whether the method has to provide caps (z-fail) or only sides (z-pass).
  bool needsCaps() const { return counting_ == StencilCounting::ZFail; }

  // A pipeline counting faces as this pass does; `layout`'s push constants are the method's.
  vk::raii::Pipeline createPipeline(vk::PipelineLayout layout, const VolumePipelineShaders& shaders) const;

  // Begins a rendering instance on the G-buffer's depth-stencil with the given depth bias
  // (reversed depth: negative pushes away from the camera), after the depth-stencil writes of
  // every earlier instance; ends with endVolumes().
  void beginVolumes(vk::CommandBuffer cmd, float biasConstant, float biasSlope) const;
  void endVolumes(vk::CommandBuffer cmd) const;
  // The bias light caps are drawn with under z-fail (see shadow_volume_pass.cpp).
  static float capBiasConstant();
  static float capBiasSlope();

  // A method's pass for one light: under z-pass the camera's count (stage "camera_count"); the
  // stencil cleared and `drawSides` recorded inside a rendering instance without depth bias,
  // followed by stage "sides"; under z-fail `drawCaps` if given, which records its own rendering
  // instances (beginVolumes) and stages; the stencil turned into the light's mask layer
  // (stage "mask").
  void recordFrame(const FrameInputs& frame, const std::function<void()>& drawSides,
                   const std::function<void()>& drawCaps) const;
  // recordFrame for vec4 triangle lists: sides, then under z-fail the caps (stage "caps"; they are
  // ignored under z-pass).
  void record(const FrameInputs& frame, const VolumeTriangles& sides, const VolumeTriangles& darkCaps,
              const VolumeTriangles& lightCaps) const;

  // Bytes of the buffers the pass owns (z-pass's count).
  uint64_t memoryBytes() const { return count_.size; }

 private:
  void recordCameraCount(const FrameInputs& frame) const;
  void beginRendering(vk::CommandBuffer cmd, bool clearStencil) const;
  void recordMask(const FrameInputs& frame) const;

  const Context& context_;
  const GBufferPass& gbuffer_;
  StencilCounting counting_;
  StencilMaskPass mask_;
  vk::raii::PipelineLayout layout_{nullptr};
  vk::raii::Pipeline pipeline_{nullptr};
  // Z-pass only.
  uint32_t triangleCount_ = 0;
  Buffer count_;
  vk::raii::DescriptorSetLayout countSetLayout_{nullptr};
  vk::raii::DescriptorPool countPool_{nullptr};
  vk::raii::DescriptorSet countSet_{nullptr};
  vk::raii::PipelineLayout countLayout_{nullptr};
  vk::raii::Pipeline countPipeline_{nullptr};
  vk::raii::PipelineLayout incrementLayout_{nullptr};
  vk::raii::Pipeline incrementPipeline_{nullptr};
};

}  // namespace sombra::gpu
