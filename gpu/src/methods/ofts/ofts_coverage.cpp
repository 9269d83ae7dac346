#include "methods/ofts/ofts_coverage.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>

#include "shaders.hpp"
#include "sombra/util/error.hpp"

namespace sombra::gpu {
namespace {

// A sample's texel coordinates are known to within half the margin: an eighth of a texel.
constexpr float kSampleErrorPixels = 0.125f;
// The projection error of the triangle's corners up to which the extension draws the triangle.
constexpr float kTriangleErrorPixels = 0.125f;
// The extra overestimation asked of the device at most, pixels.
constexpr float kWantedExtraPixels = 0.5f;

struct RasterConstants {
  VkBool32 depthBound;
  float growPixels;
  float triangleError;
};

}  // namespace

OftsCoverage oftsCoverage(const Context& context, LightGridOptions::Coverage choice) {
  const DeviceFeatures& f = context.features();
  if (choice != LightGridOptions::Coverage::Raster) return OftsCoverage::Compute;
  if (!f.has(DeviceFeature::GeometryShader) || !f.fragmentStoresAndAtomics)
    throw UnsupportedError("ofts with ofts-coverage raster needs geometryShader and fragmentStoresAndAtomics");
  return f.has(DeviceFeature::ConservativeRasterization) ? OftsCoverage::Conservative : OftsCoverage::Enlarged;
}

const char* oftsCoverageName(OftsCoverage coverage) {
  switch (coverage) {
    case OftsCoverage::Compute: return "compute";
    case OftsCoverage::Conservative: return "raster (VK_EXT_conservative_rasterization)";
    case OftsCoverage::Enlarged: return "raster (triangles enlarged in a geometry shader)";
  }
  return "";
}

OftsRaster::OftsRaster(const Context& context, const ComputeBindings& bindings, uint32_t size, bool depthBound,
                       bool conservative)
    : size_(size) {
  const DeviceFeatures& f = context.features();
  // Every texel holding a point within kTriangleErrorPixels + kSampleErrorPixels of the drawn
  // triangle (either way along x and y: sqrt 2 along the normal), after the rasterizer snapped
  // its corners to the sub-pixel grid, must be drawn, with a 1/64 pixel guard for the push's own
  // rounding: overestimation draws every texel the pushed triangle touches (the device's extra
  // size pushes too); without it a texel is drawn where its centre is inside, so the push adds
  // half the texel's diagonal (and the guard keeps centres off the edges).
  const float extra = conservative ? std::min(f.maxExtraOverestimation, kWantedExtraPixels) : 0.0f;
  const float needed = std::sqrt(2.0f) * (kTriangleErrorPixels + kSampleErrorPixels) +
                       std::ldexp(1.0f, -int(f.subPixelPrecisionBits)) + 1.0f / 64.0f;
  const float grow = conservative ? std::max(0.0f, needed - extra) : needed + std::sqrt(0.5f) + 1.0f / 64.0f;
  const RasterConstants constants{depthBound, grow, kTriangleErrorPixels * 2.0f / float(size)};
  const std::array entries = {vk::SpecializationMapEntry(0, offsetof(RasterConstants, depthBound), sizeof(VkBool32)),
                              vk::SpecializationMapEntry(1, offsetof(RasterConstants, growPixels), sizeof(float)),
                              vk::SpecializationMapEntry(2, offsetof(RasterConstants, triangleError), sizeof(float))};
  const vk::SpecializationInfo specialization(uint32_t(entries.size()), entries.data(), sizeof(constants), &constants);
  const vk::SpecializationInfo fragmentSpecialization(1, entries.data(), sizeof(VkBool32), &constants.depthBound);
  const vk::raii::ShaderModule vertex = context.shaderModule(shader_ofts_raster_vert());
  const vk::raii::ShaderModule geometry = context.shaderModule(shader_ofts_raster_geom());
  const vk::raii::ShaderModule fragment = context.shaderModule(shader_ofts_raster_frag());
  const std::array stages = {
      vk::PipelineShaderStageCreateInfo({}, vk::ShaderStageFlagBits::eVertex, *vertex, "main"),
      vk::PipelineShaderStageCreateInfo({}, vk::ShaderStageFlagBits::eGeometry, *geometry, "main", &specialization),
      vk::PipelineShaderStageCreateInfo({}, vk::ShaderStageFlagBits::eFragment, *fragment, "main",
                                        &fragmentSpecialization)};
  const vk::PipelineVertexInputStateCreateInfo vertexInput;
  const vk::PipelineInputAssemblyStateCreateInfo assembly({}, vk::PrimitiveTopology::ePointList);
  const vk::Viewport viewport(0.0f, 0.0f, float(size), float(size), 0.0f, 1.0f);
  const vk::Rect2D scissor({0, 0}, {size, size});
  const vk::PipelineViewportStateCreateInfo viewportState({}, viewport, scissor);
  // A triangle covers its texels seen from either side.
  vk::PipelineRasterizationStateCreateInfo raster({}, false, false, vk::PolygonMode::eFill, vk::CullModeFlagBits::eNone,
                                                  vk::FrontFace::eCounterClockwise, false, 0.0f, 0.0f, 0.0f, 1.0f);
  const vk::PipelineRasterizationConservativeStateCreateInfoEXT overestimate(
      {}, vk::ConservativeRasterizationModeEXT::eOverestimate, extra);
  if (conservative) raster.pNext = &overestimate;
  const vk::PipelineMultisampleStateCreateInfo multisample({}, vk::SampleCountFlagBits::e1);
  const vk::PipelineColorBlendStateCreateInfo blend({}, false, {}, {});
  const vk::PipelineRenderingCreateInfo rendering;
  vk::GraphicsPipelineCreateInfo info({}, stages, &vertexInput, &assembly, nullptr, &viewportState, &raster,
                                      &multisample, nullptr, &blend, nullptr, *bindings.layout);
  info.pNext = &rendering;
  pipeline_ = context.createPipeline(info);
}

void OftsRaster::record(vk::CommandBuffer cmd, const ComputeBindings& bindings, const LightGridFrame& frame) const {
  const vk::RenderingInfo rendering({}, vk::Rect2D({0, 0}, {size_, size_}), 1, 0, {}, nullptr, nullptr);
  cmd.beginRendering(rendering);
  cmd.bindPipeline(vk::PipelineBindPoint::eGraphics, *pipeline_);
  cmd.bindDescriptorSets(vk::PipelineBindPoint::eGraphics, *bindings.layout, 0, *bindings.set, {});
  cmd.pushConstants<LightGridFrame>(*bindings.layout, kOftsStages, 0, frame);
  cmd.draw(frame.triangleCount, 1, 0, 0);
  cmd.endRendering();
}

}  // namespace sombra::gpu
