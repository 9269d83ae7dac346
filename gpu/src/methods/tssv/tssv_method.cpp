#include "methods/tssv/tssv_method.hpp"

#include <stdexcept>
#include <vector>

#include "adjacency_buffers.hpp"
#include "compute_stage.hpp"
#include "methods/tssv/edge_patches.hpp"
#include "shaders.hpp"
#include "stencil/adjacency_pulling.hpp"
#include "stencil/geometry_caps.hpp"

namespace sombra::gpu {
namespace {

using Stage = vk::ShaderStageFlagBits;

class TssvMethod final : public ShadowMethod {
 public:
  TssvMethod(const Context& context, const Scene& scene, const GBufferPass& gbuffer, const EdgeAdjacency& adjacency,
             const std::vector<glm::uvec4>& patches, StencilCounting counting)
      : light_(scene.light), adjacency_(context, adjacency), patchCount_(uint32_t(patches.size())),
        patches_(uploadStorage(context, patches)),
        volumes_(context, gbuffer, &adjacency_, light_, counting, "tssv"),
        pulling_(context, adjacency_, patches_,
                 Stage::eTessellationControl | Stage::eTessellationEvaluation | Stage::eGeometry),
        caps_(volumes_, pulling_, adjacency_.triangleCount) {
    VolumePipelineShaders shaders;
    shaders.stages = {{Stage::eVertex, &shader_vertex_pulling_vert()},
                      {Stage::eTessellationControl, &shader_tssv_sides_tesc()},
                      {Stage::eTessellationEvaluation, &shader_tssv_sides_tese()}};
    shaders.topology = vk::PrimitiveTopology::ePatchList;
    shaders.patchControlPoints = 1;
    sides_ = volumes_.createPipeline(pulling_.layout(), shaders);
  }

  void record(vk::CommandBuffer cmd, uint32_t slot, StageTimer& timer, const ViewConstants& view) override {
    const VolumeConstants constants{view.viewProjection, light_, 0};
    const auto drawSides = [&] {
      cmd.bindPipeline(vk::PipelineBindPoint::eGraphics, *sides_);
      pulling_.bind(cmd, constants);
      if (patchCount_ > 0) cmd.draw(patchCount_, 1, 0, 0);
    };
    volumes_.recordFrame(cmd, slot, timer, view, drawSides,
                         [&] { caps_.record(cmd, slot, timer, constants, true, "caps"); });
  }

  uint64_t memoryBytes() const override { return adjacency_.bytes() + patches_.size + volumes_.memoryBytes(); }

 private:
  glm::vec4 light_;
  AdjacencyBuffers adjacency_;
  uint32_t patchCount_;
  Buffer patches_;
  ShadowVolumePass volumes_;
  AdjacencyPulling pulling_;
  GeometryCaps caps_;
  vk::raii::Pipeline sides_{nullptr};
};

}  // namespace

std::unique_ptr<ShadowMethod> createTssvMethod(const Context& context, const Scene& scene, const GBufferPass& gbuffer,
                                               StencilCounting counting) {
  Context::require(context.features().tessellationShader, "method tssv", "tessellationShader");
  Context::require(context.features().geometryShader, "method tssv", "geometryShader");
  if (!(scene.light.w >= 0.0f)) throw std::invalid_argument("method tssv: the light must have w >= 0");
  const EdgeAdjacency adjacency = buildAdjacency(scene);
  const uint32_t level = context.physicalDevice().getProperties().limits.maxTessellationGenerationLevel;
  const std::vector<glm::uvec4> patches = edgePatches(adjacency, maxPatchOpposites(level));
  return std::make_unique<TssvMethod>(context, scene, gbuffer, adjacency, patches, counting);
}

}  // namespace sombra::gpu
