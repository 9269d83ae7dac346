#pragma once
// The draw path every stencil shadow-volume method shares: counting of homogeneous volume faces
// against the G-buffer depth with two-sided stencil and depth clamp, z-fail (Carmack's reverse,
// Alg. 3: sides and both caps) or z-pass (Heidmann, Alg. 1: sides only, plus the camera's own
// count), then the stencil-to-mask pass. Where more than 255 volumes may overlap, which an 8-bit
// stencil reads as none, the same faces are counted in a float colour attachment instead.
#include <array>
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "adjacency_buffers.hpp"
#include "frame_inputs.hpp"
#include "gbuffer/gbuffer_pass.hpp"
#include "shadow_method.hpp"
#include "stencil/side_clip.h"
#include "stencil/stencil_mask.hpp"

namespace sombra::gpu {

enum class StencilCounting { ZFail, ZPass };

// Whether some frame may count with z-pass, which needs the camera's count (the adjacency).
inline bool mayCountZPass(const MethodOptions& options) {
  return options.stencil.counting != StencilOptions::Counting::ZFail;
}

// Where a light's volume faces are counted: the 8-bit stencil (wraps at 256), or a float colour
// attachment with additive blending (exact up to 2^24), whose fragments run the counting's depth
// test inverted for z-fail, since colour is written where the depth test passes.
enum class VolumeCounter { Stencil, Float };

// Triangles of one kind in a vec4 vertex buffer: `count` of them from `firstTriangle`, counted
// after two vec4 of padding at the buffer's start; two more follow its last triangle. Each vertex
// reads its buffer neighbours two either side, to see its whole triangle (shadow_volume.vert.glsl).
struct VolumeTriangles {
  vk::Buffer vertices;
  uint32_t firstTriangle = 0;
  uint32_t count = 0;

  static VolumeTriangles direct(vk::Buffer vertices, uint32_t firstTriangle, uint32_t count) {
    VolumeTriangles t;
    t.vertices = vertices;
    t.firstTriangle = firstTriangle;
    t.count = count;
    return t;
  }
};

// The shader stages and input of a pipeline that draws volume faces; the rest of its state
// (an empty fragment stage unless one is given, depth clamp, no culling, the counting's stencil
// operations or blending, dynamic viewport, scissor and depth bias) is the pass's.
struct VolumePipelineShaders {
  struct Stage {
    vk::ShaderStageFlagBits stage;
    const std::vector<uint32_t>* spirv;  // entry point main
  };
  std::vector<Stage> stages;  // vertex to geometry or tessellation evaluation, optionally fragment
  // With a fragment stage in `stages`: the float counter's, which also writes the count as
  // glsl/volume_count.glslh does.
  const std::vector<uint32_t>* countingFragment = nullptr;
  std::vector<vk::VertexInputBindingDescription> bindings;
  std::vector<vk::VertexInputAttributeDescription> attributes;
  vk::PrimitiveTopology topology = vk::PrimitiveTopology::eTriangleList;
  uint32_t patchControlPoints = 0;  // > 0 with tessellation stages
  // The winding counted as a front face. Clockwise for faces emitted in reverse of their own
  // winding (tssv-triangle-two-pass's draw of odd key orders), which then count as it would.
  vk::FrontFace frontFace = vk::FrontFace::eCounterClockwise;
};

// A method's volume pipeline for each counter and counting; ShadowVolumePass::bind() binds the one
// of the light being recorded. Every one a light may need (the float counter's where
// floatCounterPossible_, each counting the option allows) is made with it, so recording never
// makes a pipeline.
class VolumePipeline {
 public:
  VolumePipeline() = default;

 private:
  friend class ShadowVolumePass;
  // [counter][counting], VolumeCounter and StencilCounting as indices.
  std::array<std::array<vk::raii::Pipeline, 2>, 2> pipelines_{{{nullptr, nullptr}, {nullptr, nullptr}}};
};

class ShadowVolumePass {
 public:
  // Counts as setup.options say (counting, volumeCounter). What `setup` refers to and, where
  // mayCountZPass(), `adjacency` (whose welded triangles and planes give the camera's count; may
  // be null otherwise) must outlive this object. The device has depthClamp (every stencil method's
  // traits require it).
  ShadowVolumePass(const MethodSetup& setup, const AdjacencyBuffers* adjacency);

  // After SceneResources::updatePositions(): forgets the counting it chose for the last camera
  // and light (whether the volumes reach the camera follows the positions) and returns whether the
  // scene's adjacency buffers kept their handles with the moved content
  // (SceneResources::adjacencyInPlace()), so that the pass and a method whose other buffers follow
  // from them keep their descriptor sets. The pass reads the scene's bounds, overlap bounds and
  // triangle tree as they are in every frame.
  bool positionsMoved() {
    lastQuery_.reset();
    return scene_.adjacencyInPlace();
  }

  // The counting of `light` in the frame of `view` (ViewConstants::up.w its near plane): see
  // CountingChoice. Under a forced "zpass" where z-pass cannot count the view, throws InputError.
  StencilCounting counting(const ViewConstants& view, const glm::vec4& light) const;
  StencilCounting counting(const FrameInputs& frame) const { return counting(frame.view, frame.light); }
  // Whether some frame may count with z-fail, for which the method has to provide caps.
  bool mayNeedCaps() const { return choice_ != StencilOptions::Counting::ZPass; }
  // Whether `frame` counts with z-fail: caps, or only sides (z-pass).
  bool needsCaps(const FrameInputs& frame) const { return counting(frame) == StencilCounting::ZFail; }

  // What the sides of `frame` are clipped to. Where the frame counts with z-pass and
  // MethodOptions::extrusion is "finite", the faces of the scene's box (grown by a margin) whose
  // inner half-space holds the camera: a sample's count is the camera's plus the side crossings on
  // the segment from the camera to the sample, a receiver inside the box, so the segment lies in
  // each of those half-spaces and no crossing is clipped. Otherwise none (z-fail's volumes stay
  // closed, to infinity).
  SideClip sideClip(const FrameInputs& frame) const;
  // The rectangle the volumes of `frame` are drawn in: with MethodOptions::scissor "box" the
  // pixels around the projection of the scene's box, a pixel wider on each side (every pixel
  // whose centre sees a receiver, and so the only ones whose count is read), when all its corners
  // lie in front of the camera; else the whole image.
  vk::Rect2D volumeScissor(const FrameInputs& frame) const;

  // Pipelines counting faces as this pass does; `layout`'s push constants are the method's, and
  // `layout` must outlive them.
  VolumePipeline createPipeline(vk::PipelineLayout layout, const VolumePipelineShaders& shaders) const;
  // Binds the pipeline of the current light's counter (within recordFrame's callbacks).
  void bind(vk::CommandBuffer cmd, const VolumePipeline& pipeline) const;

  // Begins a rendering instance on the G-buffer's depth-stencil (and the float counter's image)
  // with the given depth bias (reversed depth: negative pushes away from the camera), after the
  // counter writes of every earlier instance; ends with endVolumes().
  void beginVolumes(vk::CommandBuffer cmd, float biasConstant, float biasSlope) const;
  void endVolumes(vk::CommandBuffer cmd) const;
  // The bias light caps are drawn with under z-fail (see shadow_volume_pass.cpp).
  static float capBiasConstant();
  static float capBiasSlope();

  // A method's pass for one light: the light's counting and counter chosen (counting();
  // MethodOptions::volumeCounter; UnsupportedError when the float one is needed and the device
  // lacks floatCounter); under z-pass the camera's count (stage "camera_count"); the counter
  // cleared and `drawSides` recorded inside a rendering instance without depth bias, followed by
  // stage "sides"; under z-fail `drawCaps` if given, which records its own rendering instances
  // (beginVolumes) and stages; the count turned into the light's mask layer (stage "mask").
  void recordFrame(const FrameInputs& frame, const std::function<void()>& drawSides,
                   const std::function<void()>& drawCaps) const;
  // recordFrame for vec4 triangle lists: sides, then under z-fail the caps (stage "caps"; they are
  // ignored under z-pass). A directional light's sides are triangles (p, q, D), fanned as
  // clippedSideFan() says.
  void record(const FrameInputs& frame, const VolumeTriangles& sides, const VolumeTriangles& darkCaps,
              const VolumeTriangles& lightCaps) const;

  // Bytes of the buffers and images the pass owns (z-pass's count; the float counter's image
  // once a light has needed it).
  uint64_t memoryBytes() const { return count_.size + (counts_ ? counts_->image.bytes : 0); }

 private:
  // The float counter's mask stage, which adds z-pass's camera count (whole, where the stencil's
  // increments add it modulo 256), made at set-up where floatCounterPossible_.
  struct FloatPipelines {
    vk::raii::DescriptorSetLayout setLayout{nullptr};
    vk::raii::PipelineLayout layout{nullptr};
    vk::raii::Pipeline mask{nullptr};
  };
  // The float counter's image and the mask stage's set over it, made when a light first needs them.
  struct FloatCounts {
    Image image;
    vk::raii::DescriptorPool pool{nullptr};
    vk::raii::DescriptorSet set{nullptr};
  };
  // The last answer of counting(): the question is asked several times per light.
  struct CountingQuery {
    glm::vec4 eye{0.0f};  // xyz: the camera, w: the near plane
    glm::vec4 light{0.0f};
    StencilCounting counting = StencilCounting::ZPass;
  };

  VolumeCounter chooseCounter(const glm::vec4& light) const;
  vk::raii::Pipeline createCountingPipeline(vk::PipelineLayout layout, const VolumePipelineShaders& shaders,
                                            VolumeCounter counter, StencilCounting counting) const;
  vk::raii::Pipeline createIncrementPipeline() const;
  // Makes floatPipelines_ (UnsupportedError without floatCounter).
  void createFloatPipelines();
  void createFloatCounts() const;
  void recordCameraCount(const FrameInputs& frame) const;
  void beginRendering(vk::CommandBuffer cmd, bool clear) const;
  void recordMask(const FrameInputs& frame) const;

  const Context& context_;
  const GBufferPass& gbuffer_;
  SceneResources& scene_;
  StencilOptions::Counting choice_;
  bool finiteSides_;  // StencilOptions::extrusion is Finite (applies to z-pass frames)
  bool scissorBox_;   // StencilOptions::scissor is Box
  StencilOptions::VolumeCounter counterChoice_;
  // Some light may take the float counter: its pipelines are made at set-up, so that recording
  // never makes one.
  bool floatCounterPossible_;
  std::string method_;         // named in errors
  StencilMaskPass mask_;
  vk::raii::PipelineLayout layout_{nullptr};
  VolumePipeline pipeline_;
  // Set by recordFrame for the light it records; read by bind() and beginVolumes() within the
  // method's callbacks.
  mutable VolumeCounter counter_ = VolumeCounter::Stencil;
  mutable StencilCounting counting_ = StencilCounting::ZPass;
  mutable std::optional<CountingQuery> lastQuery_;
  mutable vk::Rect2D scissor_;
  std::optional<FloatPipelines> floatPipelines_;
  mutable std::optional<FloatCounts> counts_;
  // The camera's count: crossings, then the stencil increments' draw command (made always, the
  // float mask stage binds it; filled where some frame may count with z-pass).
  Buffer count_;
  uint32_t triangleCount_ = 0;
  vk::raii::DescriptorSetLayout countSetLayout_{nullptr};
  vk::raii::DescriptorPool countPool_{nullptr};
  vk::raii::DescriptorSet countSet_{nullptr};
  vk::raii::PipelineLayout countLayout_{nullptr};
  SharedPipeline countPipeline_{nullptr};
  vk::raii::PipelineLayout incrementLayout_{nullptr};
  vk::raii::Pipeline incrementPipeline_{nullptr};
};

}  // namespace sombra::gpu
