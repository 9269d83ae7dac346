#pragma once
// How ofts' triangles find the texels of the irregular z-buffer they may shadow samples of
// (--ofts-coverage), and the rasterization path: every triangle drawn into the active faces'
// grids (one viewport of the grid's size, the face a flat attribute), each fragment testing its
// texel's samples (ofts_raster.geom.glsl, ofts_raster.frag.glsl). Both paths visit the texels of
// light_grid_coverage_bounds.glslh, so the mask is the same.
#include "compute_stage.hpp"
#include "light_grids/light_grid.hpp"
#include "sombra/gpu/method_options.hpp"

namespace sombra::gpu {

enum class OftsCoverage {
  Compute,       // ofts_traverse.comp.glsl: one invocation per triangle walks its coverage
  Conservative,  // rasterized with VK_EXT_conservative_rasterization (overestimation)
  Enlarged,      // rasterized as triangles enlarged in a geometry shader (rectangles where too thin)
};

// What `choice` runs on `context`'s device: raster is the extension where the device has it, else
// the enlarged triangles; auto is compute (on lavapipe the fastest,
// docs/history/PERFORMANCE-2026-12.md). Throws UnsupportedError where raster lacks geometryShader
// or fragmentStoresAndAtomics.
OftsCoverage oftsCoverage(const Context& context, LightGridOptions::Coverage choice);
// "compute", "raster (VK_EXT_conservative_rasterization)", "raster (triangles enlarged in a
// geometry shader)".
const char* oftsCoverageName(OftsCoverage coverage);

// The stages that see ofts' descriptor set and push constants on the rasterization path.
inline constexpr vk::ShaderStageFlags kOftsStages =
    vk::ShaderStageFlagBits::eCompute | vk::ShaderStageFlagBits::eGeometry | vk::ShaderStageFlagBits::eFragment;

// The graphics pipeline of the rasterization path over ofts' descriptor set (`bindings`, whose
// stages are kOftsStages) for grids of `size` texels per face; `conservative`: rasterized with
// VK_EXT_conservative_rasterization's overestimation (the device must have it enabled).
class OftsRaster {
 public:
  OftsRaster(const Context& context, const ComputeBindings& bindings, uint32_t size, bool depthBound,
             bool conservative);
  // Draws every triangle for `frame`; the lists must be visible to the geometry and fragment
  // stages, whose storage writes the caller orders before their readers.
  void record(vk::CommandBuffer cmd, const ComputeBindings& bindings, const LightGridFrame& frame) const;

 private:
  uint32_t size_;
  vk::raii::Pipeline pipeline_{nullptr};
};

}  // namespace sombra::gpu
