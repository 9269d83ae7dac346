#include "methods/cssv/cssv_method.hpp"

#include "compute_stage.hpp"
#include "methods/cssv/cssv_constants.h"
#include "shaders.hpp"
#include "sombra/gpu/stages.hpp"
#include "stencil/silhouette_volume.hpp"

namespace sombra::gpu {
namespace {

using Parameters = glsl::CssvConstants;

class CssvMethod final : public ShadowMethod {
 public:
  explicit CssvMethod(const MethodSetup& setup)
      : adjacency_(setup.scene.adjacencyBuffers()),
        volumes_(setup, &adjacency_),
        silhouetteVolume_(setup.context, volumes_, adjacency_) {
    const AdjacencyBuffers& a = adjacency_;
    silhouette_ = computeStage<5>(
        setup.context, shader_cssv_silhouette_comp(),
        {&a.instances, &a.opposites, &a.planes, &silhouetteVolume_.command(), &silhouetteVolume_.copies()},
        sizeof(Parameters));
  }

  void record(const FrameInputs& frame) override {
    silhouetteVolume_.recordReset(frame.cmd);
    const uint32_t count = adjacency_.instanceCount;
    if (count > 0)
      silhouette_.dispatch(frame.cmd, Parameters{frame.light, count, SilhouetteVolume::verticesPerCopy(frame.light)},
                           (count + 63) / 64);
    frame.mark(stage::kSilhouette);
    silhouetteVolume_.record(frame);
  }

  // The silhouette is found from the adjacency buffers in every frame: moved in place, nothing else
  // follows the positions.
  bool updatesOnMove() const override { return true; }
  bool positionsMoved() override { return volumes_.positionsMoved(); }

  uint64_t memoryBytes() const override {
    return adjacency_.bytes() + volumes_.memoryBytes() + silhouetteVolume_.memoryBytes();
  }

 private:
  const AdjacencyBuffers& adjacency_;
  ShadowVolumePass volumes_;
  SilhouetteVolume silhouetteVolume_;
  ComputeStage silhouette_;
};

}  // namespace

std::unique_ptr<ShadowMethod> createCssvMethod(const MethodSetup& setup) { return std::make_unique<CssvMethod>(setup); }

}  // namespace sombra::gpu
