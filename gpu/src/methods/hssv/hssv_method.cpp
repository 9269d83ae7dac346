#include "methods/hssv/hssv_method.hpp"

#include <array>
#include <optional>
#include <vector>

#include "compute_stage.hpp"
#include "methods/hssv/hssv_octree_buffers.hpp"
#include "shaders.hpp"
#include "sombra/gpu/stages.hpp"
#include "sombra/octree/geometry.hpp"
#include "sombra/util/check.hpp"
#include "stencil/silhouette_volume.hpp"

namespace sombra::gpu {
namespace {

// Push constants of cssv_silhouette.comp.glsl (the fallback).
struct BruteForceParameters {
  glm::vec4 light;
  uint32_t count;
  uint32_t verticesPerCopy;
};

struct RangesParameters {
  uint32_t lowestVoxel;
  uint32_t maxWorkGroups;
};

struct SilhouetteParameters {
  glm::vec4 light;
  uint32_t verticesPerCopy;
};

OctreeParameters octreeParameters() {
  OctreeParameters p;
  p.depth = 4;
  p.outsideDepth = 0;  // lights outside the box take the fallback
  return p;
}

// hssv_silhouette.comp.glsl over `buffers`, its specialisation constant 0 (kCompressed) saying
// whether the octree's IDs are compressed.
ComputeStage createSilhouetteStage(const Context& context, const std::array<const Buffer*, 8>& buffers,
                                   uint32_t pushBytes, HssvIds encoding) {
  ComputeBindings bindings = computeBindings(context, std::vector<StorageResource>(buffers.begin(), buffers.end()), pushBytes);
  const vk::Bool32 compressed = encoding == HssvIds::Compressed;
  const vk::SpecializationMapEntry entry(0, 0, sizeof(vk::Bool32));
  const vk::SpecializationInfo specialization(1, &entry, sizeof(compressed), &compressed);
  ComputeStage s;
  s.pipeline = bindings.pipeline(context, shader_hssv_silhouette_comp(), &specialization);
  s.setLayout = std::move(bindings.setLayout);
  s.pool = std::move(bindings.pool);
  s.set = std::move(bindings.set);
  s.layout = std::move(bindings.layout);
  return s;
}

// The octree's kernels and buffers; which of its voxels the light is in is decided per frame.
struct OctreePath {
  OctreePath(const Context& context, const Octree& octree, HssvIds encoding) : octree(context, octree, encoding) {
    using Usage = vk::BufferUsageFlagBits;
    ranges = context.createBuffer(vk::DeviceSize(this->octree.maxRanges) * sizeof(glm::uvec4), Usage::eStorageBuffer,
                                  Memory::DeviceLocal);
    header = context.createBuffer(sizeof(glm::uvec4), Usage::eStorageBuffer | Usage::eIndirectBuffer,
                                  Memory::DeviceLocal);
  }

  HssvOctreeBuffers octree;
  Buffer ranges;  // uvec4 per edge range, rewritten every frame
  Buffer header;  // the second kernel's VkDispatchIndirectCommand and the range count
  ComputeStage rangesStage;
  ComputeStage silhouetteStage;
};

class HssvMethod final : public ShadowMethod {
 public:
  explicit HssvMethod(const MethodSetup& setup)
      : context_(setup.context),
        scene_(setup.scene),
        adjacency_(setup.scene.adjacencyBuffers()),
        volumes_(setup, &adjacency_),
        silhouetteVolume_(setup.context, volumes_, adjacency_),
        encoding_(setup.options.hssv.ids),
        geometry_(setup.scene.bounds(), octreeParameters().depth, octreeParameters().scale) {
    const AdjacencyBuffers& a = adjacency_;
    const SilhouetteVolume& v = silhouetteVolume_;
    bruteForce_ = computeStage<5>(context_, shader_cssv_silhouette_comp(),
                                  {&a.instances, &a.opposites, &a.planes, &v.command(), &v.copies()},
                                  sizeof(BruteForceParameters));
    maxWorkGroups_ = context_.physicalDevice().getProperties().limits.maxComputeWorkGroupCount[0];
  }

  // The octree is built and uploaded the first time a light is inside its box, so that a scene
  // only ever lit from outside never pays for it.
  void prepare(uint32_t, const std::vector<glm::vec4>& lights, std::map<std::string, double>&) override {
    if (path_) return;
    for (const glm::vec4& light : lights)
      if (lowestVoxel(light)) {
        createPath();
        return;
      }
  }

  void record(const FrameInputs& frame) override {
    using Stage = vk::PipelineStageFlagBits2;
    using Access = vk::AccessFlagBits2;
    const vk::CommandBuffer cmd = frame.cmd;
    silhouetteVolume_.recordReset(cmd);
    const uint32_t perCopy = SilhouetteVolume::verticesPerCopy(frame.light);
    const std::optional<uint64_t> lowest = lowestVoxel(frame.light);
    if (lowest) {
      SOMBRA_CHECK(path_.has_value());
      // The previous pass's second kernel has read the ranges before they are rewritten (its
      // indirect read of the header is ordered by recordReset()).
      memoryBarrier(cmd, Stage::eComputeShader, Access::eShaderStorageRead, Stage::eComputeShader,
                    Access::eShaderStorageWrite);
      path_->rangesStage.dispatch(cmd, RangesParameters{uint32_t(*lowest), maxWorkGroups_}, 1);
      frame.mark(stage::kEdgeRanges);
      memoryBarrier(cmd, Stage::eComputeShader, Access::eShaderStorageWrite,
                    Stage::eComputeShader | Stage::eDrawIndirect,
                    Access::eShaderStorageRead | Access::eIndirectCommandRead);
      const ComputeStage& s = path_->silhouetteStage;
      cmd.bindPipeline(vk::PipelineBindPoint::eCompute, *s.pipeline);
      cmd.bindDescriptorSets(vk::PipelineBindPoint::eCompute, *s.layout, 0, *s.set, {});
      cmd.pushConstants<SilhouetteParameters>(*s.layout, vk::ShaderStageFlagBits::eCompute, 0,
                                              SilhouetteParameters{frame.light, perCopy});
      cmd.dispatchIndirect(*path_->header.buffer, 0);
    } else if (const uint32_t count = adjacency_.instanceCount; count > 0) {
      bruteForce_.dispatch(cmd, BruteForceParameters{frame.light, count, perCopy}, (count + 63) / 64);
    }
    frame.mark(stage::kSilhouette);
    silhouetteVolume_.record(frame);
  }

  uint64_t memoryBytes() const override {
    uint64_t bytes = adjacency_.bytes() + volumes_.memoryBytes() + silhouetteVolume_.memoryBytes();
    if (path_) bytes += path_->octree.bytes() + path_->ranges.size + path_->header.size;
    return bytes;
  }

 private:
  std::optional<uint64_t> lowestVoxel(const glm::vec4& light) const {
    return light.w != 0.0f ? geometry_.lowestVoxel(glm::vec3(light) / light.w) : std::nullopt;
  }

  void createPath() {
    path_.emplace(context_, scene_.octree(octreeParameters()), encoding_);
    OctreePath& p = *path_;
    const AdjacencyBuffers& a = adjacency_;
    const SilhouetteVolume& v = silhouetteVolume_;
    p.rangesStage = computeStage<4>(context_, shader_hssv_ranges_comp(),
                                    {&p.octree.nodeFirstGroup, &p.octree.groups, &p.ranges, &p.header},
                                    sizeof(RangesParameters));
    p.silhouetteStage = createSilhouetteStage(
        context_,
        {&p.ranges, &p.header, &p.octree.ids, &a.instances, &a.opposites, &a.planes, &v.command(), &v.copies()},
        sizeof(SilhouetteParameters), encoding_);
  }

  const Context& context_;
  SceneResources& scene_;
  const AdjacencyBuffers& adjacency_;
  ShadowVolumePass volumes_;
  SilhouetteVolume silhouetteVolume_;
  HssvIds encoding_;
  OctreeGeometry geometry_;
  std::optional<OctreePath> path_;  // once a light was inside the octree
  uint32_t maxWorkGroups_ = 0;
  ComputeStage bruteForce_;  // lights outside the octree
};

}  // namespace

std::unique_ptr<ShadowMethod> createHssvMethod(const MethodSetup& setup) { return std::make_unique<HssvMethod>(setup); }

}  // namespace sombra::gpu
