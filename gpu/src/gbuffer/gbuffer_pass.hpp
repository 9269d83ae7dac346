#pragma once
// The G-buffer every method shades from, the shadow mask it writes, and the pass that fills them.
#include <cstdint>
#include <vector>

#include "compute_stage.hpp"
#include "context.hpp"
#include "scene_resources.hpp"
#include "sombra/gpu/method_options.hpp"
#include "view.hpp"

namespace sombra::gpu {

struct GBufferTargets {
  uint32_t width = 0;
  uint32_t height = 0;
  uint32_t lightCount = 1;
  // Position and normal are undefined on the background (pixels whose triangle is ~0u): read them
  // only where the triangle image holds a triangle.
  Image position;      // RGBA32F sample position, w its error bound (gbuffer_sample.glslh)
  Image normal;        // RGBA32F unit normal facing the camera (w = 0)
  Image triangle;      // R32_UINT scene triangle index, ~0u on the background
  // Reversed depth (cleared to 0), each sample's pushed a few depth units towards the camera (see
  // gbuffer_pass.cpp), and stencil (cleared to 0); view: both aspects.
  Image depthStencil;
  // The depth aspect alone, for sampling (methods that read the G-buffer depth in shaders; the
  // image must then be in DEPTH_STENCIL_READ_ONLY_OPTIMAL or GENERAL).
  vk::raii::ImageView depthView{nullptr};
  // R8_UNORM array, one layer per light: 1 lit, 0 shadow, or in doubt (glsl/mask_values.glslh),
  // written by the methods (storage image through mask.view, an image2DArray; colour attachment
  // through maskLayers[light]).
  Image mask;
  std::vector<vk::raii::ImageView> maskLayers;

  uint64_t bytes() const { return position.bytes + normal.bytes + triangle.bytes + depthStencil.bytes + mask.bytes; }
};

class GBufferPass {
 public:
  // Draws the scene's uploaded geometry (`scene` must outlive this object) into targets of
  // width x height with `lightCount` mask layers. `planes`: where each triangle's plane and the
  // samples are computed: in the vertex stage of a non-indexed draw (gbuffer_planes.vert.glsl), in
  // every fragment, or once per pixel by a compute pass after a visibility pass that rasterizes
  // the depth and the triangle index alone (gbuffer_resolve.comp.glsl) from per-triangle planes
  // computed here once (gbuffer_triangle_planes.comp.glsl); the targets hold the same bits every
  // way.
  GBufferPass(const Context& context, const SceneResources& scene, uint32_t width, uint32_t height,
              uint32_t lightCount, FrameOptions::GBufferPlanes planes);

  // Records the pass with `view` (with GBufferPlanes::Visibility, the visibility pass and the
  // resolve). Afterwards the colour images are in GENERAL, visible to compute and fragment shaders
  // and copies, and depth-stencil in DEPTH_STENCIL_ATTACHMENT_OPTIMAL, visible to later depth tests;
  // the mask is in GENERAL with undefined contents.
  void record(vk::CommandBuffer cmd, const ViewConstants& view) const;

  // After SceneResources::updatePositions(), with no frame using this pass in flight: computes
  // again what depends on the positions (GBufferPlanes::Visibility's planes; waits for it).
  void positionsMoved();

  const GBufferTargets& targets() const { return targets_; }
  // GBufferPlanes::Visibility's per-triangle planes; empty (size 0) the other ways.
  uint64_t planeBytes() const { return trianglePlanes_.size; }

 private:
  const SceneResources& scene_;
  FrameOptions::GBufferPlanes planes_;
  GBufferTargets targets_;
  vk::raii::DescriptorSetLayout setLayout_{nullptr};
  vk::raii::DescriptorPool descriptorPool_{nullptr};
  vk::raii::DescriptorSet descriptorSet_{nullptr};
  vk::raii::PipelineLayout layout_{nullptr};
  vk::raii::Pipeline pipeline_{nullptr};
  ComputeBindings resolveBindings_;  // GBufferPlanes::Visibility: the resolve's set and layout
  SharedPipeline resolve_{nullptr};
  // GBufferPlanes::Visibility: 3 vec4 per triangle (gbuffer_triangle_planes.comp.glsl) and the
  // stage that computes them with the context (positionsMoved()).
  Buffer trianglePlanes_;
  ComputeStage planesStage_;
  const Context& context_;
};

}  // namespace sombra::gpu
