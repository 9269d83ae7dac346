#include "methods/cpusv/cpusv_method.hpp"

#include <algorithm>
#include <cstring>
#include <optional>

#include "sombra/shadow_volume/geometry.hpp"
#include "sombra/silhouette/extractor.hpp"
#include "sombra/topology/adjacency.hpp"
#include "sombra/util/timer.hpp"
#include "stencil/shadow_volume_pass.hpp"

namespace sombra::gpu {
namespace {

constexpr uint32_t kSlots = 3;  // one upload buffer per frame in flight (Renderer's ring)

class CpusvMethod final : public ShadowMethod {
 public:
  CpusvMethod(const Context& context, const Scene& scene, const GBufferPass& gbuffer, StencilCounting counting,
              const std::string& algorithm, const std::string& kernel)
      : context_(context),
        light_(scene.light),
        algorithm_(parseAlgorithm(algorithm)),
        kernel_(parseKernel(kernel)),
        adjacency_(buildAdjacency(scene)),
        extractor_(adjacency_),
        slots_(kSlots) {
    // Only z-pass reads the adjacency on the GPU (the camera's count).
    if (counting == StencilCounting::ZPass) zPassAdjacency_.emplace(context, adjacency_);
    volumes_.emplace(context, gbuffer, zPassAdjacency_ ? &*zPassAdjacency_ : nullptr, light_, counting, "cpusv");
  }

  void prepare(uint32_t slot, std::map<std::string, double>& cpuMs) override {
    const Timer silhouetteTimer;
    const Silhouette& silhouette = extractor_.extract(light_, algorithm_, kernel_);
    cpuMs["silhouette_cpu"] = silhouetteTimer.milliseconds();
    const Timer volumeTimer;
    const ShadowVolumeGeometry volume = buildShadowVolume(adjacency_, silhouette, light_, volumes_->needsCaps());
    cpuMs["volume_cpu"] = volumeTimer.milliseconds();

    const Timer uploadTimer;
    Slot& s = slots_[slot];
    s.sides = uint32_t(volume.sides.size());
    s.darkCaps = uint32_t(volume.darkCaps.size());
    s.lightCaps = uint32_t(volume.lightCaps.size());
    const vk::DeviceSize bytes = vk::DeviceSize(s.sides + s.darkCaps + s.lightCaps) * sizeof(HomogeneousTriangle);
    // This slot's previous frame has completed, so its buffer may be replaced.
    if (bytes > s.vertices.size)
      s.vertices = context_.createBuffer(std::max<vk::DeviceSize>(bytes, 2 * s.vertices.size),
                                         vk::BufferUsageFlagBits::eVertexBuffer, Memory::HostVisible);
    auto* out = static_cast<HomogeneousTriangle*>(s.vertices.mapped);
    for (const auto* part : {&volume.sides, &volume.darkCaps, &volume.lightCaps}) {
      if (part->empty()) continue;
      std::memcpy(out, part->data(), part->size() * sizeof(HomogeneousTriangle));
      out += part->size();
    }
    cpuMs["upload_cpu"] = uploadTimer.milliseconds();
  }

  void record(vk::CommandBuffer cmd, uint32_t slot, StageTimer& timer, const ViewConstants& view) override {
    const Slot& s = slots_[slot];
    const vk::Buffer buffer = *s.vertices.buffer;
    volumes_->record(cmd, slot, timer, view, VolumeTriangles::direct(buffer, 0, s.sides),
                    VolumeTriangles::direct(buffer, s.sides, s.darkCaps),
                    VolumeTriangles::direct(buffer, s.sides + s.darkCaps, s.lightCaps));
  }

  uint64_t memoryBytes() const override {
    uint64_t bytes = volumes_->memoryBytes() + (zPassAdjacency_ ? zPassAdjacency_->bytes() : 0);
    for (const Slot& s : slots_) bytes += s.vertices.size;
    return bytes;
  }

 private:
  struct Slot {
    Buffer vertices;  // sides, then dark caps, then light caps
    uint32_t sides = 0, darkCaps = 0, lightCaps = 0;
  };

  const Context& context_;
  glm::vec4 light_;
  MultiplicityAlgorithm algorithm_;
  SilhouetteKernel kernel_;
  EdgeAdjacency adjacency_;
  SilhouetteExtractor extractor_;
  std::vector<Slot> slots_;
  std::optional<AdjacencyBuffers> zPassAdjacency_;
  std::optional<ShadowVolumePass> volumes_;
};

}  // namespace

std::unique_ptr<ShadowMethod> createCpusvMethod(const Context& context, const Scene& scene, const GBufferPass& gbuffer,
                                                StencilCounting counting, const std::string& algorithm,
                                                const std::string& kernel) {
  return std::make_unique<CpusvMethod>(context, scene, gbuffer, counting, algorithm, kernel);
}

}  // namespace sombra::gpu
