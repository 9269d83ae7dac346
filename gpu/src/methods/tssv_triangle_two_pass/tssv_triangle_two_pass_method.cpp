#include "methods/tssv_triangle_two_pass/tssv_triangle_two_pass_method.hpp"

#include <algorithm>
#include <optional>
#include <stdexcept>
#include <string>

#include "adjacency_buffers.hpp"
#include "shaders.hpp"
#include "sombra/topology/adjacency.hpp"
#include "stencil/adjacency_pulling.hpp"
#include "stencil/geometry_caps.hpp"

namespace sombra::gpu {
namespace {

using Stage = vk::ShaderStageFlagBits;

// Patches per draw: lavapipe gives wrong geometry when the vertices it tessellates for one draw
// pass 65536 (a patch here has 36), so the triangles are drawn in batches.
constexpr uint32_t kPatchesPerDraw = 1024;

class TssvTriangleTwoPassMethod final : public ShadowMethod {
 public:
  TssvTriangleTwoPassMethod(const Context& context, const Scene& scene, const GBufferPass& gbuffer,
                            StencilCounting counting)
      : light_(scene.light), adjacency_(context, buildAdjacency(scene)),
        volumes_(context, gbuffer, &adjacency_, light_, counting, "tssv-triangle-two-pass"),
        pulling_(context, adjacency_, adjacency_.instances,
                 Stage::eTessellationControl | Stage::eTessellationEvaluation | Stage::eGeometry) {
    VolumePipelineShaders shaders;
    shaders.stages = {{Stage::eVertex, &shader_tssv_triangle_pulling_vert()},
                      {Stage::eTessellationControl, &shader_tssv_triangle_two_pass_tesc()},
                      {Stage::eTessellationEvaluation, &shader_tssv_triangle_two_pass_tese()}};
    shaders.topology = vk::PrimitiveTopology::ePatchList;
    shaders.patchControlPoints = 1;
    pipeline_ = volumes_.createPipeline(pulling_.layout(), shaders);
    if (volumes_.needsCaps()) caps_.emplace(volumes_, pulling_, adjacency_.triangleCount);
  }

  void record(vk::CommandBuffer cmd, uint32_t slot, StageTimer& timer, const ViewConstants& view) override {
    const VolumeConstants constants{view.viewProjection, light_, 0};
    volumes_.recordBeforeVolumes(cmd, slot, timer, view);
    volumes_.beginVolumes(cmd, 0.0f, 0.0f);
    cmd.bindPipeline(vk::PipelineBindPoint::eGraphics, *pipeline_);
    pulling_.bind(cmd, constants);
    for (uint32_t first = 0; first < adjacency_.triangleCount; first += kPatchesPerDraw)
      cmd.draw(std::min(kPatchesPerDraw, adjacency_.triangleCount - first), 1, first, 0);
    volumes_.endVolumes(cmd);
    timer.mark(cmd, slot, "sides");
    if (caps_) caps_->record(cmd, slot, timer, constants, false, "caps");
    volumes_.recordMask(cmd, slot, timer);
  }

  uint64_t memoryBytes() const override { return adjacency_.bytes() + volumes_.memoryBytes(); }

 private:
  glm::vec4 light_;
  AdjacencyBuffers adjacency_;
  ShadowVolumePass volumes_;
  AdjacencyPulling pulling_;
  vk::raii::Pipeline pipeline_{nullptr};
  std::optional<GeometryCaps> caps_;
};

}  // namespace

std::unique_ptr<ShadowMethod> createTssvTriangleTwoPassMethod(const Context& context, const Scene& scene,
                                                              const GBufferPass& gbuffer, StencilCounting counting) {
  const char* who = "method tssv-triangle-two-pass";
  Context::require(context.features().tessellationShader, who, "tessellationShader");
  Context::require(context.features().geometryShader, who, "geometryShader");
  if (!(scene.light.w >= 0.0f)) throw std::invalid_argument(std::string(who) + ": the light must have w >= 0");
  return std::make_unique<TssvTriangleTwoPassMethod>(context, scene, gbuffer, counting);
}

}  // namespace sombra::gpu
