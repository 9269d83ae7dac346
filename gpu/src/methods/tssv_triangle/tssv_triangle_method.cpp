#include "methods/tssv_triangle/tssv_triangle_method.hpp"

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

struct Variant {
  const char* name;
  const std::vector<uint32_t>& control;
  const std::vector<uint32_t>& evaluation;
  const std::vector<uint32_t>& fragment;
  vk::ShaderStageFlags pullingStages;
  bool lightCapPass;      // light caps drawn by GeometryCaps after the tessellated volumes
  const char* volumeStage;
};

class TssvTriangleMethod final : public ShadowMethod {
 public:
  TssvTriangleMethod(const Context& context, const Scene& scene, const GBufferPass& gbuffer, const Variant& variant,
                     StencilCounting counting)
      : light_(scene.light), adjacency_(context, buildAdjacency(scene)),
        volumes_(context, gbuffer, &adjacency_, light_, counting, variant.name),
        pulling_(context, adjacency_, adjacency_.instances, variant.pullingStages),
        volumeStage_(variant.volumeStage) {
    const vk::raii::ShaderModule vertex = context.shaderModule(shader_vertex_pulling_vert());
    const vk::raii::ShaderModule control = context.shaderModule(variant.control);
    const vk::raii::ShaderModule evaluation = context.shaderModule(variant.evaluation);
    const vk::raii::ShaderModule fragment = context.shaderModule(variant.fragment);
    VolumePipelineShaders shaders;
    shaders.stages = {shaderStage(Stage::eVertex, vertex), shaderStage(Stage::eTessellationControl, control),
                      shaderStage(Stage::eTessellationEvaluation, evaluation), shaderStage(Stage::eFragment, fragment)};
    shaders.topology = vk::PrimitiveTopology::ePatchList;
    shaders.patchControlPoints = 1;
    pipeline_ = volumes_.createPipeline(pulling_.layout(), shaders);
    if (variant.lightCapPass && volumes_.needsCaps()) caps_.emplace(context, volumes_, pulling_, adjacency_.triangleCount);
  }

  void record(vk::CommandBuffer cmd, uint32_t slot, StageTimer& timer, const ViewConstants& view) override {
    const VolumeConstants constants{view.viewProjection, light_, 0};
    volumes_.recordBeforeVolumes(cmd, slot, timer, view);
    volumes_.beginVolumes(cmd, 0.0f, 0.0f);
    cmd.bindPipeline(vk::PipelineBindPoint::eGraphics, *pipeline_);
    pulling_.bind(cmd, constants);
    if (adjacency_.triangleCount > 0) cmd.draw(adjacency_.triangleCount, 1, 0, 0);
    volumes_.endVolumes(cmd);
    timer.mark(cmd, slot, volumeStage_);
    if (caps_) caps_->record(cmd, slot, timer, constants, false, "caps");
    volumes_.recordMask(cmd, slot, timer);
  }

  uint64_t memoryBytes() const override { return adjacency_.bytes() + volumes_.memoryBytes(); }

 private:
  glm::vec4 light_;
  AdjacencyBuffers adjacency_;
  ShadowVolumePass volumes_;
  AdjacencyPulling pulling_;
  std::string volumeStage_;
  vk::raii::Pipeline pipeline_{nullptr};
  std::optional<GeometryCaps> caps_;
};

std::unique_ptr<ShadowMethod> create(const Context& context, const Scene& scene, const GBufferPass& gbuffer,
                                     const Variant& variant, StencilCounting counting) {
  const std::string who = std::string("method ") + variant.name;
  Context::require(context.features().tessellationShader, who, "tessellationShader");
  if (variant.lightCapPass) Context::require(context.features().geometryShader, who, "geometryShader");
  if (!(scene.light.w >= 0.0f)) throw std::invalid_argument(who + ": the light must have w >= 0");
  return std::make_unique<TssvTriangleMethod>(context, scene, gbuffer, variant, counting);
}

}  // namespace

std::unique_ptr<ShadowMethod> createTssvTriangleMethod(const Context& context, const Scene& scene,
                                                       const GBufferPass& gbuffer, StencilCounting counting) {
  const Variant variant{"tssv-triangle",
                        shader_tssv_triangle_tesc(),
                        shader_tssv_triangle_tese(),
                        shader_tssv_triangle_frag(),
                        Stage::eTessellationControl | Stage::eTessellationEvaluation,
                        false,
                        "volumes"};
  return create(context, scene, gbuffer, variant, counting);
}

std::unique_ptr<ShadowMethod> createTssvTriangleTwoPassMethod(const Context& context, const Scene& scene,
                                                              const GBufferPass& gbuffer, StencilCounting counting) {
  const Variant variant{"tssv-triangle-two-pass",
                        shader_tssv_triangle_two_pass_tesc(),
                        shader_tssv_triangle_two_pass_tese(),
                        shader_shadow_volume_frag(),
                        Stage::eTessellationControl | Stage::eTessellationEvaluation | Stage::eGeometry,
                        true,
                        "sides"};
  return create(context, scene, gbuffer, variant, counting);
}

}  // namespace sombra::gpu
