#include "methods/gssv/gssv_method.hpp"

#include "shaders.hpp"
#include "stencil/adjacency_pulling.hpp"
#include "stencil/geometry_caps.hpp"

namespace sombra::gpu {
namespace {

// The geometry shader's max_vertices (12) holds |m| <= 2 side copies; the device minimum of
// maxGeometryOutputVertices is 256.
constexpr uint32_t kMaxOpposites = 2;

class GssvMethod final : public ShadowMethod {
 public:
  explicit GssvMethod(const MethodSetup& setup)
      : adjacency_(setup.scene.adjacencyBuffers(kMaxOpposites)),
        volumes_(setup, &adjacency_),
        pulling_(setup.context, adjacency_, adjacency_.instances, vk::ShaderStageFlagBits::eGeometry),
        caps_(volumes_, pulling_, adjacency_.triangleCount) {
    VolumePipelineShaders shaders;
    shaders.stages = {{vk::ShaderStageFlagBits::eVertex, &shader_vertex_pulling_vert()},
                      {vk::ShaderStageFlagBits::eGeometry, &shader_gssv_sides_geom()}};
    shaders.topology = vk::PrimitiveTopology::ePointList;
    sides_ = volumes_.createPipeline(pulling_.layout(), shaders);
  }

  void record(const FrameInputs& frame) override {
    const VolumeConstants constants{frame.view.viewProjection, frame.light, 0, 0.0f, 0.0f, volumes_.sideClip(frame)};
    const auto drawSides = [&] {
      volumes_.bind(frame.cmd, sides_);
      pulling_.bind(frame.cmd, constants);
      if (adjacency_.instanceCount > 0) frame.cmd.draw(adjacency_.instanceCount, 1, 0, 0);
    };
    volumes_.recordFrame(frame, drawSides, [&] { caps_.record(frame, constants, true); });
  }

  // The sides and caps are pulled from the adjacency buffers in every frame: moved in place, nothing else
  // follows the positions.
  bool updatesOnMove() const override { return true; }
  bool positionsMoved() override { return volumes_.positionsMoved(); }

  uint64_t memoryBytes() const override { return adjacency_.bytes() + volumes_.memoryBytes(); }

 private:
  const AdjacencyBuffers& adjacency_;
  ShadowVolumePass volumes_;
  AdjacencyPulling pulling_;
  GeometryCaps caps_;
  VolumePipeline sides_;
};

}  // namespace

std::unique_ptr<ShadowMethod> createGssvMethod(const MethodSetup& setup) { return std::make_unique<GssvMethod>(setup); }

}  // namespace sombra::gpu
