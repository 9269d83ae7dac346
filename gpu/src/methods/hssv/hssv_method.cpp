#include "methods/hssv/hssv_method.hpp"

#include <algorithm>
#include <array>
#include <optional>
#include <vector>

#include <spdlog/spdlog.h>

#include "compute_stage.hpp"
#include "methods/cssv/cssv_constants.h"
#include "methods/hssv/hssv_cluster_list_constants.h"
#include "methods/hssv/hssv_clusters_constants.h"
#include "methods/hssv/hssv_edge_clusters.hpp"
#include "methods/hssv/hssv_octree_buffers.hpp"
#include "methods/hssv/hssv_ranges_constants.h"
#include "methods/hssv/hssv_silhouette_constants.h"
#include "renderer_hooks.hpp"
#include "shaders.hpp"
#include "sombra/gpu/stages.hpp"
#include "sombra/octree/geometry.hpp"
#include "sombra/octree/instance_planes.hpp"
#include "sombra/octree/outside_geometry.hpp"
#include "sombra/util/timer.hpp"
#include "stencil/silhouette_volume.hpp"

namespace sombra::gpu {
namespace {

// Push constants of cssv_silhouette.comp.glsl (the fallback).
using BruteForceParameters = glsl::CssvConstants;
using ClusterListParameters = glsl::HssvClusterListConstants;
using ClustersParameters = glsl::HssvClustersConstants;
using RangesParameters = glsl::HssvRangesConstants;
using SilhouetteParameters = glsl::HssvSilhouetteConstants;

// Depth 4 inside the box; lights outside it and directional lights traverse the outside
// hierarchy's face trees of depth 2 (docs/PERFORMANCE.md: depth 2 tests about a third of the
// instances there, depth 3 a fifth for 4 to 5 times the memory and build time).
OctreeParameters octreeParameters() {
  OctreeParameters p;
  p.depth = 4;
  p.outsideDepth = 2;
  return p;
}

// hssv_silhouette.comp.glsl over 9 buffers (bound with the octree), its specialisation constants
// saying whether the octree's IDs are compressed (0, kCompressed) and whether they fill several
// buffers (1, kSeveralIdBuffers: with one, the kernel reads it without choosing).
ComputeStage createSilhouetteStage(const Context& context, uint32_t pushBytes, HssvIds encoding, bool severalIdBuffers) {
  const std::array<uint32_t, 2> constants = {encoding == HssvIds::Compressed ? 1u : 0u, severalIdBuffers ? 1u : 0u};
  const std::array<vk::SpecializationMapEntry, 2> entries = {vk::SpecializationMapEntry(0, 0, sizeof(uint32_t)),
                                                             vk::SpecializationMapEntry(1, 4, sizeof(uint32_t))};
  const vk::SpecializationInfo specialization(uint32_t(entries.size()), entries.data(), sizeof(constants),
                                              constants.data());
  return computeStageLayout<9>(context, shader_hssv_silhouette_comp(), pushBytes, &specialization);
}

// The octree's buffers; which of its voxels the light is in is decided per frame.
struct OctreePath {
  OctreePath(const Context& context, const Octree& octree, const InstancePlanes& instancePlanes, HssvIds encoding,
             bool withOutside, uint64_t idBufferBytes)
      : octree(context, octree, encoding, withOutside, idBufferBytes) {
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
        hierarchy_(setup.options.hssv.hierarchy),
        idBufferBytes_(idBufferBytes(setup.context)),
        geometry_(setup.scene.bounds(), octreeParameters().depth, octreeParameters().scale),
        outside_(geometry_.rootMin(), geometry_.rootMax(), octreeParameters().outsideDepth,
                 octreeParameters().outsideFar) {
    const AdjacencyBuffers& a = adjacency_;
    const SilhouetteVolume& v = silhouetteVolume_;
    bruteForce_ = computeStage<5>(context_, shader_cssv_silhouette_comp(),
                                  {&a.instances, &a.opposites, &a.planes, &v.command(), &v.copies()},
                                  sizeof(BruteForceParameters));
    maxWorkGroups_ = context_.physicalDevice().getProperties().limits.maxComputeWorkGroupCount[0];
    // The octree path's kernels are made here, before any frame; their sets wait for its buffers,
    // which say whether the second reads one ID buffer or several.
    rangesStage_ = computeStageLayout<4>(context_, shader_hssv_ranges_comp(), sizeof(RangesParameters));
    for (const bool several : {false, true})
      silhouetteStages_[several] = createSilhouetteStage(context_, sizeof(SilhouetteParameters), encoding_, several);
    maxClusterGroups_ = maxClusterGroups(maxWorkGroups_);
    clusterListStage_ = computeStageLayout<3>(context_, shader_hssv_cluster_list_comp(), sizeof(ClusterListParameters));
    clustersStage_ = computeStageLayout<9>(context_, shader_hssv_clusters_comp(), sizeof(ClustersParameters));
  }

  // The octree is built and uploaded the first time a light that takes it is in it or in its
  // outside hierarchy, so that a scene only ever lit beyond them never pays for it; that frame has
  // the CPU stage octree_build_cpu. The edge clusters likewise the first time a light takes them
  // (edge_clusters_cpu); where their slot planes would exceed maxStorageBufferRange they are never
  // built (a warning) and those lights take brute force.
  void prepare(uint32_t, const ViewConstants&, const std::vector<glm::vec4>& lights,
               std::map<std::string, double>& cpuMs) override {
    const auto takes = [&](const glm::vec4& light) { return takesClusters(light); };
    if (!clusters_ && !clustersTried_ && !moved_ && std::any_of(lights.begin(), lights.end(), takes)) {
      clustersTried_ = true;
      const uint64_t range = context_.physicalDevice().getProperties().limits.maxStorageBufferRange;
      const uint64_t slots = uint64_t{adjacency_.instanceCount} + EdgeClusterLayout::kClusterSize;
      if (slots * 2 * sizeof(glm::vec4) > range) {
        spdlog::warn("hssv: the edge clusters' planes would exceed maxStorageBufferRange ({} MB); the lights that "
                     "take them take brute force",
                     range >> 20);
      } else {
        const Timer build;
        clusters_.emplace(context_, scene_.adjacency());
        const HssvEdgeClusters& c = *clusters_;
        const AdjacencyBuffers& a = adjacency_;
        const SilhouetteVolume& v = silhouetteVolume_;
        bindBuffers<3>(context_, clusterListStage_, {&c.bounds, &c.list, &c.header});
        bindBuffers<9>(context_, clustersStage_,
                       {&a.instances, &a.opposites, &a.planes, &c.slots, &c.planes, &c.list, &c.header, &v.command(),
                        &v.copies()});
        cpuMs[stage::kEdgeClustersBuild] += build.milliseconds();
      }
    }
    if (path_ || pathTried_) return;
    for (const glm::vec4& light : lights)
      if (!takesClusters(light) && lowestNode(light, true)) {
        const Timer build;
        createPath();
        cpuMs[stage::kOctreeBuild] += build.milliseconds();
        return;
      }
  }

  // The adjacency buffers are moved in place. The octree's voxels' edge sets and the clusters'
  // bounds follow the positions,
  // and building it again costs seconds on the CPU for a scene of 100k edges, more than brute force
  // saves in many frames (Sec. 7.8: HSSV does not handle deformation): once the scene has moved,
  // every light takes brute force (no stage edge_ranges; path benches count
  // hssv_brute_force_lights) until the scene is opened again.
  bool updatesOnMove() const override { return true; }
  bool positionsMoved() override {
    if (!volumes_.positionsMoved()) return false;
    rangesStage_.set = vk::raii::DescriptorSet(nullptr);
    for (ComputeStage& stage : silhouetteStages_) stage.set = vk::raii::DescriptorSet(nullptr);
    clusterListStage_.set = vk::raii::DescriptorSet(nullptr);
    clustersStage_.set = vk::raii::DescriptorSet(nullptr);
    path_.reset();
    clusters_.reset();
    pathTried_ = true;
    moved_ = true;
    return true;
  }

  void record(const FrameInputs& frame) override {
    using Stage = vk::PipelineStageFlagBits2;
    using Access = vk::AccessFlagBits2;
    const vk::CommandBuffer cmd = frame.cmd;
    silhouetteVolume_.recordReset(cmd);
    const uint32_t perCopy = SilhouetteVolume::verticesPerCopy(frame.light);
    const std::optional<TreeNode> lowest =
        path_ && !takesClusters(frame.light) ? lowestNode(frame.light, path_->octree.treeCount() > 1) : std::nullopt;
    if (clusters_ && takesClusters(frame.light)) {
      const HssvEdgeClusters& c = *clusters_;
      // The previous pass's second kernel has read the list and its header (the dispatch too)
      // before they are rewritten.
      memoryBarrier(cmd, Stage::eComputeShader | Stage::eDrawIndirect,
                    Access::eShaderStorageRead | Access::eIndirectCommandRead, Stage::eTransfer | Stage::eComputeShader,
                    Access::eTransferWrite | Access::eShaderStorageWrite);
      cmd.updateBuffer<glm::uvec4>(*c.header.buffer, 0, glm::uvec4(0, 1, 1, 0));
      memoryBarrier(cmd, Stage::eTransfer, Access::eTransferWrite, Stage::eComputeShader,
                    Access::eShaderStorageRead | Access::eShaderStorageWrite);
      clusterListStage_.dispatch(
          cmd, ClusterListParameters{frame.light, c.clusterCount, c.boundedClusters, maxClusterGroups_},
          (c.clusterCount + 63) / 64);
      frame.mark(stage::kClusterList);
      memoryBarrier(cmd, Stage::eComputeShader, Access::eShaderStorageWrite,
                    Stage::eComputeShader | Stage::eDrawIndirect,
                    Access::eShaderStorageRead | Access::eIndirectCommandRead);
      clustersStage_.dispatchIndirect(cmd, ClustersParameters{frame.light, c.boundedClusters, perCopy}, c.header);
    } else if (lowest) {
      // The previous pass's second kernel has read the ranges before they are rewritten (its
      // indirect read of the header is ordered by recordReset()).
      memoryBarrier(cmd, Stage::eComputeShader, Access::eShaderStorageRead, Stage::eComputeShader,
                    Access::eShaderStorageWrite);
      rangesStage_.dispatch(
          cmd, RangesParameters{uint32_t(lowest->node), maxWorkGroups_, path_->octree.nodeBase[lowest->tree]}, 1);
      frame.mark(stage::kEdgeRanges);
      memoryBarrier(cmd, Stage::eComputeShader, Access::eShaderStorageWrite,
                    Stage::eComputeShader | Stage::eDrawIndirect,
                    Access::eShaderStorageRead | Access::eIndirectCommandRead);
      silhouetteStages_[path_->octree.ids.size() > 1].dispatchIndirect(
          cmd, SilhouetteParameters{frame.light, perCopy, path_->slotCount}, path_->header);
    } else {
      frame.counts[count::kHssvBruteForceLights] += 1.0;
      if (const uint32_t count = adjacency_.instanceCount; count > 0)
        bruteForce_.dispatch(cmd, BruteForceParameters{frame.light, count, perCopy}, (count + 63) / 64);
    }
    frame.mark(stage::kSilhouette);
    silhouetteVolume_.record(frame);
  }

  uint64_t memoryBytes() const override {
    uint64_t bytes = adjacency_.bytes() + volumes_.memoryBytes() + silhouetteVolume_.memoryBytes();
    if (path_) bytes += path_->octree.bytes() + path_->slotPlanes.size + path_->ranges.size + path_->header.size;
    if (clusters_) bytes += clusters_->bytes();
    return bytes;
  }

 private:
  // Tree 0 is the octree, 1 + f the outside hierarchy's face f (HssvOctreeBuffers).
  struct TreeNode {
    uint32_t tree;
    uint64_t node;
  };
  // Whether `light`'s silhouette takes the edge clusters (--hssv-hierarchy) rather than the octree:
  // under auto every light but a point light in the octree's box, where the octree's path is
  // shorter than the outside hierarchy's and tests fewer edges than the clusters keep.
  bool takesClusters(const glm::vec4& light) const {
    using H = HssvOptions::Hierarchy;
    if (hierarchy_ != H::Auto) return hierarchy_ == H::Clusters;
    return light.w == 0.0f || !geometry_.lowestVoxel(glm::vec3(light) / light.w);
  }

  // withOutside: the outside hierarchy's cells too.
  std::optional<TreeNode> lowestNode(const glm::vec4& light, bool withOutside) const {
    if (light.w != 0.0f)
      if (const std::optional<uint64_t> voxel = geometry_.lowestVoxel(glm::vec3(light) / light.w))
        return TreeNode{0, *voxel};
    if (!withOutside) return std::nullopt;
    const glm::vec4 point = light.w != 0.0f ? glm::vec4(glm::vec3(light) / light.w, 1.0f) : light;
    if (const std::optional<OutsideCell> cell = outside_.cell(point)) return TreeNode{1 + cell->face, cell->node};
    return std::nullopt;
  }

  // The most bytes of one ID buffer: maxStorageBufferRange, or less where the environment's
  // SOMBRA_HSSV_ID_BUFFER_BYTES says (gpu_hssv_test splits a small scene's IDs with it).
  static uint64_t idBufferBytes(const Context& context) {
    return limitFromEnvironment("SOMBRA_HSSV_ID_BUFFER_BYTES",
                                context.physicalDevice().getProperties().limits.maxStorageBufferRange);
  }

  // The most work groups of the clusters' second kernel: maxComputeWorkGroupCount[0], or fewer
  // where the environment's SOMBRA_HSSV_CLUSTER_GROUPS says (gpu_hssv_test makes its work groups
  // stride over the list with it).
  static uint32_t maxClusterGroups(uint32_t maxWorkGroups) {
    return uint32_t(limitFromEnvironment("SOMBRA_HSSV_CLUSTER_GROUPS", maxWorkGroups));
  }

  // The outside hierarchy is left out where the IDs with it would need more ID buffers than there
  // are (its lights take brute force), and the whole path where the octree's alone would or its
  // slot planes would exceed maxStorageBufferRange (every light takes brute force); either is a
  // warning.
  void createPath() {
    pathTried_ = true;
    const Octree& octree = scene_.octree(octreeParameters());
    const uint64_t range = context_.physicalDevice().getProperties().limits.maxStorageBufferRange;
    const InstancePlanes planes(scene_.adjacency());
    const uint32_t maxBuffers = HssvOctreeBuffers::kMaxIdBuffers;
    if (uint64_t{planes.instanceCount()} * planes.slotCount() * sizeof(glm::vec4) > range ||
        !HssvOctreeBuffers::idBufferWords(octree, encoding_, false, idBufferBytes_)) {
      spdlog::warn("hssv: the octree's buffers exceed maxStorageBufferRange ({} MB) or its IDs {} buffers of {} "
                   "bytes; every light takes brute force",
                   range >> 20, maxBuffers, idBufferBytes_);
      return;
    }
    const bool withOutside = HssvOctreeBuffers::idBufferWords(octree, encoding_, true, idBufferBytes_).has_value();
    if (!withOutside)
      spdlog::warn("hssv: the outside hierarchy's IDs exceed {} buffers of {} bytes; lights outside the octree take "
                   "brute force",
                   maxBuffers, idBufferBytes_);
    path_.emplace(context_, octree, planes, encoding_, withOutside, idBufferBytes_);
    OctreePath& p = *path_;
    const SilhouetteVolume& v = silhouetteVolume_;
    const std::vector<Buffer>& ids = p.octree.ids;
    static_assert(HssvOctreeBuffers::kMaxIdBuffers == 4, "the silhouette stage binds ids0..ids3");
    const auto idBuffer = [&](size_t k) { return &ids[k < ids.size() ? k : 0]; };
    bindBuffers<4>(context_, rangesStage_, {&p.octree.nodeFirstGroup, &p.octree.groups, &p.ranges, &p.header});
    bindBuffers<9>(context_, silhouetteStages_[ids.size() > 1],
                   {&p.ranges, &p.header, idBuffer(0), idBuffer(1), idBuffer(2), idBuffer(3), &p.slotPlanes,
                    &v.command(), &v.copies()});
  }

  const Context& context_;
  SceneResources& scene_;
  const AdjacencyBuffers& adjacency_;
  ShadowVolumePass volumes_;
  SilhouetteVolume silhouetteVolume_;
  HssvIds encoding_;
  HssvOptions::Hierarchy hierarchy_;
  uint64_t idBufferBytes_;
  OctreeGeometry geometry_;
  OutsideGeometry outside_;          // as the octree's outside hierarchy has it
  std::optional<OctreePath> path_;  // once a light was in the octree or its outside hierarchy
  bool pathTried_ = false;          // createPath() ran, path_ or not, or the scene moved
  std::optional<HssvEdgeClusters> clusters_;  // once a light took them
  bool clustersTried_ = false;                // they were built, or found too large
  bool moved_ = false;                        // the scene moved: every light takes brute force
  // The clusters' kernels (the list, the silhouette over it); their sets bind the clusters' buffers
  ComputeStage clusterListStage_;
  ComputeStage clustersStage_;
  uint32_t maxClusterGroups_ = 0;
  ComputeStage rangesStage_;        // the path's kernels; their sets bind its buffers
  std::array<ComputeStage, 2> silhouetteStages_;  // the octree's IDs in one buffer, in several
  uint32_t maxWorkGroups_ = 0;
  ComputeStage bruteForce_;  // lights beyond the octree and its outside hierarchy
};

}  // namespace

std::unique_ptr<ShadowMethod> createHssvMethod(const MethodSetup& setup) { return std::make_unique<HssvMethod>(setup); }

}  // namespace sombra::gpu
