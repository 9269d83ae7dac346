#include "methods/gssv/gssv_method.hpp"

#include <stdexcept>

#include "adjacency_buffers.hpp"
#include "shaders.hpp"
#include "sombra/topology/adjacency.hpp"
#include "stencil/adjacency_pulling.hpp"
#include "stencil/geometry_caps.hpp"

namespace sombra::gpu {
namespace {

// The geometry shader's max_vertices (12) holds |m| <= 2 side copies; the device minimum of
// maxGeometryOutputVertices is 256.
constexpr uint32_t kMaxOpposites = 2;

class GssvMethod final : public ShadowMethod {
 public:
  GssvMethod(const Context& context, const Scene& scene, const GBufferPass& gbuffer, const EdgeAdjacency& adjacency,
             StencilCounting counting)
      : light_(scene.light), adjacency_(context, adjacency),
        volumes_(context, gbuffer, &adjacency_, light_, counting, "gssv"),
        pulling_(context, adjacency_, adjacency_.instances,
                 vk::ShaderStageFlagBits::eGeometry),
        caps_(volumes_, pulling_, adjacency_.triangleCount) {
    VolumePipelineShaders shaders;
    shaders.stages = {{vk::ShaderStageFlagBits::eVertex, &shader_vertex_pulling_vert()},
                      {vk::ShaderStageFlagBits::eGeometry, &shader_gssv_sides_geom()}};
    shaders.topology = vk::PrimitiveTopology::ePointList;
    sides_ = volumes_.createPipeline(pulling_.layout(), shaders);
  }

  void record(vk::CommandBuffer cmd, uint32_t slot, StageTimer& timer, const ViewConstants& view) override {
    const VolumeConstants constants{view.viewProjection, light_, 0};
    const auto drawSides = [&] {
      cmd.bindPipeline(vk::PipelineBindPoint::eGraphics, *sides_);
      pulling_.bind(cmd, constants);
      if (adjacency_.instanceCount > 0) cmd.draw(adjacency_.instanceCount, 1, 0, 0);
    };
    volumes_.recordFrame(cmd, slot, timer, view, drawSides,
                         [&] { caps_.record(cmd, slot, timer, constants, true, "caps"); });
  }

  uint64_t memoryBytes() const override { return adjacency_.bytes() + volumes_.memoryBytes(); }

 private:
  glm::vec4 light_;
  AdjacencyBuffers adjacency_;
  ShadowVolumePass volumes_;
  AdjacencyPulling pulling_;
  GeometryCaps caps_;
  vk::raii::Pipeline sides_{nullptr};
};

}  // namespace

std::unique_ptr<ShadowMethod> createGssvMethod(const Context& context, const Scene& scene, const GBufferPass& gbuffer,
                                               StencilCounting counting) {
  Context::require(context.features().geometryShader, "method gssv", "geometryShader");
  if (!(scene.light.w >= 0.0f)) throw std::invalid_argument("method gssv: the light must have w >= 0");
  const EdgeAdjacency adjacency = buildAdjacency(scene, AdjacencyOptions{kMaxOpposites});
  return std::make_unique<GssvMethod>(context, scene, gbuffer, adjacency, counting);
}

}  // namespace sombra::gpu
