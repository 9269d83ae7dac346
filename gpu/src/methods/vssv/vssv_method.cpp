#include "methods/vssv/vssv_method.hpp"

#include <limits>
#include <vector>

#include <fmt/format.h>

#include "compute_stage.hpp"
#include "shaders.hpp"
#include "stencil/adjacency_pulling.hpp"
#include "stencil/geometry_caps.hpp"
#include "sombra/util/error.hpp"

namespace sombra::gpu {
namespace {

// Six vertices per side slot of a point light.
constexpr uint32_t kVerticesPerSlot = 6;

// Slot k (one per opposite vertex, in the adjacency's order) holds the uvec4 of the instance whose
// opposites include k, so that k - first opposite is the slot's copy index within its instance.
std::vector<glm::uvec4> sideSlots(const EdgeAdjacency& adjacency) {
  std::vector<glm::uvec4> slots(adjacency.oppositeTriangle.size());
  for (uint32_t i = 0; i < adjacency.instanceCount(); ++i) {
    const uint32_t e = adjacency.instanceEdge[i];
    const uint32_t first = adjacency.instanceFirstOpposite[i];
    const uint32_t end = adjacency.instanceFirstOpposite[i + 1];
    for (uint32_t k = first; k < end; ++k) slots[k] = {adjacency.edgeA[e], adjacency.edgeB[e], first, end - first};
  }
  return slots;
}

class VssvMethod final : public ShadowMethod {
 public:
  explicit VssvMethod(const MethodSetup& setup)
      : context_(setup.context), scene_(setup.scene), adjacency_(setup.scene.adjacencyBuffers()),
        slots_(slotBuffer(setup)),
        volumes_(setup, &adjacency_),
        pulling_(setup.context, adjacency_, slots_,
                 vk::ShaderStageFlagBits::eVertex | vk::ShaderStageFlagBits::eGeometry),
        caps_(volumes_, pulling_, adjacency_.triangleCount) {
    VolumePipelineShaders shaders;
    shaders.stages = {{vk::ShaderStageFlagBits::eVertex, &shader_vssv_sides_vert()}};
    sides_ = volumes_.createPipeline(pulling_.layout(), shaders);
  }

  void record(const FrameInputs& frame) override {
    const VolumeConstants constants{frame.view.viewProjection, frame.light, 0, 0.0f, 0.0f, volumes_.sideClip(frame)};
    const uint32_t perSlot = frame.light.w == 0.0f ? 3 : kVerticesPerSlot;
    const auto drawSides = [&] {
      volumes_.bind(frame.cmd, sides_);
      pulling_.bind(frame.cmd, constants);
      if (adjacency_.oppositeCount > 0) frame.cmd.draw(perSlot * adjacency_.oppositeCount, 1, 0, 0);
    };
    volumes_.recordFrame(frame, drawSides, [&] { caps_.record(frame, constants, true); });
  }

  // The side slots name welded vertices, whose order follows the positions: rewritten in place
  // with the adjacency buffers (same count), the rest pulled from those in every frame.
  bool updatesOnMove() const override { return true; }
  bool positionsMoved() override {
    if (!volumes_.positionsMoved()) return false;
    const std::vector<glm::uvec4> slots = sideSlots(scene_.adjacency());
    if (!slots.empty()) context_.writeBuffer(slots_, slots.data(), slots.size() * sizeof(glm::uvec4));
    return true;
  }

  uint64_t memoryBytes() const override { return adjacency_.bytes() + slots_.size + volumes_.memoryBytes(); }

 private:
  static Buffer slotBuffer(const MethodSetup& setup) {
    const EdgeAdjacency& adjacency = setup.scene.adjacency();
    if (adjacency.oppositeTriangle.size() > std::numeric_limits<uint32_t>::max() / kVerticesPerSlot)
      throw UnsupportedError(fmt::format("vssv: {} side slots exceed the {} vertices of one draw",
                                         adjacency.oppositeTriangle.size(), std::numeric_limits<uint32_t>::max()));
    return uploadStorage(setup.context, sideSlots(adjacency), {}, "vssv side slots");
  }

  const Context& context_;
  SceneResources& scene_;
  const AdjacencyBuffers& adjacency_;
  Buffer slots_;
  ShadowVolumePass volumes_;
  AdjacencyPulling pulling_;
  GeometryCaps caps_;
  VolumePipeline sides_;
};

}  // namespace

std::unique_ptr<ShadowMethod> createVssvMethod(const MethodSetup& setup) { return std::make_unique<VssvMethod>(setup); }

}  // namespace sombra::gpu
