#include "methods/hssv/hssv_method.hpp"

#include <array>
#include <optional>
#include <vector>

#include "compute_stage.hpp"
#include "methods/hssv/hssv_octree_buffers.hpp"
#include "shaders.hpp"
#include "sombra/gpu/stages.hpp"
#include "sombra/octree/geometry.hpp"
#include "sombra/octree/instance_planes.hpp"
#include "sombra/octree/outside_geometry.hpp"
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
  uint32_t nodeBase;
};

struct SilhouetteParameters {
  glm::vec4 light;
  uint32_t verticesPerCopy;
  uint32_t slotCount;
};

// Depth 4 inside the box; lights outside it and directional lights traverse the outside
// hierarchy's face trees of depth 2 (docs/PERFORMANCE.md: depth 2 tests about a third of the
// instances there, depth 3 a fifth for 4 to 5 times the memory and build time).
OctreeParameters octreeParameters() {
  OctreeParameters p;
  p.depth = 4;
  p.outsideDepth = 2;
  return p;
}

// hssv_silhouette.comp.glsl over `buffers`, its specialisation constant 0 (kCompressed) saying
// whether the octree's IDs are compressed.
ComputeStage createSilhouetteStage(const Context& context, const std::array<const Buffer*, 6>& buffers,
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
  OctreePath(const Context& context, const Octree& octree, const EdgeAdjacency& adjacency, HssvIds encoding)
      : octree(context, octree, encoding) {
    const InstancePlanes instancePlanes(adjacency);
    slotCount = instancePlanes.slotCount();
    const glm::vec4* first = instancePlanes.slots(0);
    slotPlanes = uploadStorage(
        context, std::vector<glm::vec4>(first, first + size_t{instancePlanes.instanceCount()} * slotCount), {},
        "hssv slot planes");
    using Usage = vk::BufferUsageFlagBits;
    ranges = context.createBuffer(vk::DeviceSize(this->octree.maxRanges) * sizeof(glm::uvec4), Usage::eStorageBuffer,
                                  Memory::DeviceLocal);
    header = context.createBuffer(sizeof(glm::uvec4), Usage::eStorageBuffer | Usage::eIndirectBuffer,
                                  Memory::DeviceLocal);
  }

  HssvOctreeBuffers octree;
  // The slot planes of every instance (InstancePlanes), what a PE test reads.
  Buffer slotPlanes;
  uint32_t slotCount = 0;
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
        encoding_(parseHssvIds(setup.options.hssvIds)),
        geometry_(setup.scene.bounds(), octreeParameters().depth, octreeParameters().scale),
        outside_(geometry_.rootMin(), geometry_.rootMax(), octreeParameters().outsideDepth,
                 octreeParameters().outsideFar) {
    const AdjacencyBuffers& a = adjacency_;
    const SilhouetteVolume& v = silhouetteVolume_;
    bruteForce_ = computeStage<5>(context_, shader_cssv_silhouette_comp(),
                                  {&a.instances, &a.opposites, &a.planes, &v.command(), &v.copies()},
                                  sizeof(BruteForceParameters));
    maxWorkGroups_ = context_.physicalDevice().getProperties().limits.maxComputeWorkGroupCount[0];
  }

  // The octree is built and uploaded the first time a light is in it or in its outside hierarchy,
  // so that a scene only ever lit beyond them never pays for it.
  void prepare(uint32_t, const std::vector<glm::vec4>& lights, std::map<std::string, double>&) override {
    if (path_) return;
    for (const glm::vec4& light : lights)
      if (lowestNode(light)) {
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
    const std::optional<TreeNode> lowest = lowestNode(frame.light);
    if (lowest) {
      SOMBRA_CHECK(path_.has_value());
      // The previous pass's second kernel has read the ranges before they are rewritten (its
      // indirect read of the header is ordered by recordReset()).
      memoryBarrier(cmd, Stage::eComputeShader, Access::eShaderStorageRead, Stage::eComputeShader,
                    Access::eShaderStorageWrite);
      path_->rangesStage.dispatch(
          cmd, RangesParameters{uint32_t(lowest->node), maxWorkGroups_, path_->octree.nodeBase[lowest->tree]}, 1);
      frame.mark(stage::kEdgeRanges);
      memoryBarrier(cmd, Stage::eComputeShader, Access::eShaderStorageWrite,
                    Stage::eComputeShader | Stage::eDrawIndirect,
                    Access::eShaderStorageRead | Access::eIndirectCommandRead);
      const ComputeStage& s = path_->silhouetteStage;
      cmd.bindPipeline(vk::PipelineBindPoint::eCompute, *s.pipeline);
      cmd.bindDescriptorSets(vk::PipelineBindPoint::eCompute, *s.layout, 0, *s.set, {});
      cmd.pushConstants<SilhouetteParameters>(*s.layout, vk::ShaderStageFlagBits::eCompute, 0,
                                              SilhouetteParameters{frame.light, perCopy, path_->slotCount});
      cmd.dispatchIndirect(*path_->header.buffer, 0);
    } else if (const uint32_t count = adjacency_.instanceCount; count > 0) {
      bruteForce_.dispatch(cmd, BruteForceParameters{frame.light, count, perCopy}, (count + 63) / 64);
    }
    frame.mark(stage::kSilhouette);
    silhouetteVolume_.record(frame);
  }

  uint64_t memoryBytes() const override {
    uint64_t bytes = adjacency_.bytes() + volumes_.memoryBytes() + silhouetteVolume_.memoryBytes();
    if (path_) bytes += path_->octree.bytes() + path_->slotPlanes.size + path_->ranges.size + path_->header.size;
    return bytes;
  }

 private:
  // Tree 0 is the octree, 1 + f the outside hierarchy's face f (HssvOctreeBuffers).
  struct TreeNode {
    uint32_t tree;
    uint64_t node;
  };
  std::optional<TreeNode> lowestNode(const glm::vec4& light) const {
    if (light.w != 0.0f)
      if (const std::optional<uint64_t> voxel = geometry_.lowestVoxel(glm::vec3(light) / light.w))
        return TreeNode{0, *voxel};
    const glm::vec4 point = light.w != 0.0f ? glm::vec4(glm::vec3(light) / light.w, 1.0f) : light;
    if (const std::optional<OutsideCell> cell = outside_.cell(point)) return TreeNode{1 + cell->face, cell->node};
    return std::nullopt;
  }

  void createPath() {
    path_.emplace(context_, scene_.octree(octreeParameters()), scene_.adjacency(), encoding_);
    OctreePath& p = *path_;
    const SilhouetteVolume& v = silhouetteVolume_;
    p.rangesStage = computeStage<4>(context_, shader_hssv_ranges_comp(),
                                    {&p.octree.nodeFirstGroup, &p.octree.groups, &p.ranges, &p.header},
                                    sizeof(RangesParameters));
    p.silhouetteStage = createSilhouetteStage(
        context_,
        {&p.ranges, &p.header, &p.octree.ids, &p.slotPlanes, &v.command(), &v.copies()},
        sizeof(SilhouetteParameters), encoding_);
  }

  const Context& context_;
  SceneResources& scene_;
  const AdjacencyBuffers& adjacency_;
  ShadowVolumePass volumes_;
  SilhouetteVolume silhouetteVolume_;
  HssvIds encoding_;
  OctreeGeometry geometry_;
  OutsideGeometry outside_;          // as the octree's outside hierarchy has it
  std::optional<OctreePath> path_;  // once a light was in the octree or its outside hierarchy
  uint32_t maxWorkGroups_ = 0;
  ComputeStage bruteForce_;  // lights beyond the octree and its outside hierarchy
};

}  // namespace

std::unique_ptr<ShadowMethod> createHssvMethod(const MethodSetup& setup) { return std::make_unique<HssvMethod>(setup); }

}  // namespace sombra::gpu
