#include "methods/cssv/cssv_method.hpp"

#include <stdexcept>

#include "adjacency_buffers.hpp"
#include "compute_stage.hpp"
#include "shaders.hpp"
#include "sombra/topology/adjacency.hpp"
#include "stencil/silhouette_volume.hpp"

namespace sombra::gpu {
namespace {

struct Parameters {
  glm::vec4 light;
  uint32_t count;
  uint32_t verticesPerCopy;
};

class CssvMethod final : public ShadowMethod {
 public:
  CssvMethod(const Context& context, const Scene& scene, const GBufferPass& gbuffer, StencilCounting counting)
      : light_(scene.light),
        adjacency_(context, buildAdjacency(scene)),
        volumes_(context, gbuffer, &adjacency_, light_, counting, "cssv"),
        silhouetteVolume_(context, volumes_, adjacency_, light_) {
    const AdjacencyBuffers& a = adjacency_;
    silhouette_ = computeStage<5>(
        context, shader_cssv_silhouette_comp(),
        {&a.instances, &a.opposites, &a.planes, &silhouetteVolume_.command(), &silhouetteVolume_.copies()},
        sizeof(Parameters));
  }

  void record(vk::CommandBuffer cmd, uint32_t slot, StageTimer& timer, const ViewConstants& view) override {
    silhouetteVolume_.recordReset(cmd);
    const uint32_t count = adjacency_.instanceCount;
    if (count > 0)
      silhouette_.dispatch(cmd, Parameters{light_, count, silhouetteVolume_.verticesPerCopy()}, (count + 63) / 64);
    timer.mark(cmd, slot, "silhouette");
    silhouetteVolume_.record(cmd, slot, timer, view);
  }

  uint64_t memoryBytes() const override {
    return adjacency_.bytes() + volumes_.memoryBytes() + silhouetteVolume_.memoryBytes();
  }

 private:
  glm::vec4 light_;
  AdjacencyBuffers adjacency_;
  ShadowVolumePass volumes_;
  SilhouetteVolume silhouetteVolume_;
  ComputeStage silhouette_;
};

}  // namespace

std::unique_ptr<ShadowMethod> createCssvMethod(const Context& context, const Scene& scene, const GBufferPass& gbuffer,
                                               StencilCounting counting) {
  return std::make_unique<CssvMethod>(context, scene, gbuffer, counting);
}

}  // namespace sombra::gpu
