#include "methods/tssv/tssv_method.hpp"

#include <vector>

#include "compute_stage.hpp"
#include "methods/tssv/edge_patches.hpp"
#include "shaders.hpp"
#include "stencil/adjacency_pulling.hpp"
#include "stencil/geometry_caps.hpp"

namespace sombra::gpu {
namespace {

using Stage = vk::ShaderStageFlagBits;

uint32_t tessellationLevel(const Context& context) {
  return context.physicalDevice().getProperties().limits.maxTessellationGenerationLevel;
}

class TssvMethod final : public ShadowMethod {
 public:
  TssvMethod(const MethodSetup& setup, const std::vector<glm::uvec4>& patches)
      : context_(setup.context), scene_(setup.scene), adjacency_(setup.scene.adjacencyBuffers()),
        patchCount_(uint32_t(patches.size())),
        patches_(uploadStorage(setup.context, patches)),
        volumes_(setup, &adjacency_),
        pulling_(setup.context, adjacency_, patches_,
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

  void record(const FrameInputs& frame) override {
    const VolumeConstants constants{frame.view.viewProjection, frame.light, 0, 0.0f, 0.0f, volumes_.sideClip(frame)};
    const auto drawSides = [&] {
      volumes_.bind(frame.cmd, sides_);
      pulling_.bind(frame.cmd, constants);
      if (patchCount_ > 0) frame.cmd.draw(patchCount_, 1, 0, 0);
    };
    volumes_.recordFrame(frame, drawSides, [&] { caps_.record(frame, constants, true); });
  }

  // The patches name welded vertices, whose order follows the positions: rewritten in place with
  // the adjacency buffers where their count is kept, the rest pulled from those in every frame.
  bool updatesOnMove() const override { return true; }
  bool positionsMoved() override {
    if (!volumes_.positionsMoved()) return false;
    const std::vector<glm::uvec4> patches = edgePatches(scene_.adjacency(), maxPatchOpposites(tessellationLevel(context_)));
    if (patches.size() != patchCount_) return false;
    if (!patches.empty()) context_.writeBuffer(patches_, patches.data(), patches.size() * sizeof(glm::uvec4));
    return true;
  }

  uint64_t memoryBytes() const override { return adjacency_.bytes() + patches_.size + volumes_.memoryBytes(); }

 private:
  const Context& context_;
  SceneResources& scene_;
  const AdjacencyBuffers& adjacency_;
  uint32_t patchCount_;
  Buffer patches_;
  ShadowVolumePass volumes_;
  AdjacencyPulling pulling_;
  GeometryCaps caps_;
  VolumePipeline sides_;
};

}  // namespace

std::unique_ptr<ShadowMethod> createTssvMethod(const MethodSetup& setup) {
  const std::vector<glm::uvec4> patches =
      edgePatches(setup.scene.adjacency(), maxPatchOpposites(tessellationLevel(setup.context)));
  return std::make_unique<TssvMethod>(setup, patches);
}

}  // namespace sombra::gpu
