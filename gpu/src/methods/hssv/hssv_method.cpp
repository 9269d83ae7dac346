#include "methods/hssv/hssv_method.hpp"

#include <algorithm>
#include <memory>
#include <optional>
#include <stdexcept>

#include <spdlog/spdlog.h>

#include "adjacency_buffers.hpp"
#include "compute_stage.hpp"
#include "methods/hssv/hssv_octree_buffers.hpp"
#include "shaders.hpp"
#include "sombra/octree/build.hpp"
#include "sombra/topology/adjacency.hpp"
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

// buildOctree() without its info-level size estimate: creating a method prints nothing.
Octree buildOctreeQuietly(const EdgeAdjacency& adjacency, const Bounds& bounds, const OctreeParameters& parameters) {
  struct Quiet {
    std::shared_ptr<spdlog::logger> logger = spdlog::default_logger();
    spdlog::level::level_enum level = logger->level();
    Quiet() { logger->set_level(std::max(level, spdlog::level::warn)); }
    ~Quiet() { logger->set_level(level); }
  } quiet;
  return buildOctree(adjacency, bounds, parameters);
}

// What a light inside the octree needs: the octree, the kernels' buffers and the light's voxel.
struct OctreePath {
  OctreePath(const Context& context, const Octree& octree, uint32_t lowestVoxel)
      : octree(context, octree), lowestVoxel(lowestVoxel) {
    using Usage = vk::BufferUsageFlagBits;
    ranges = context.createBuffer(vk::DeviceSize(this->octree.maxRanges) * sizeof(glm::uvec2), Usage::eStorageBuffer,
                                  Memory::DeviceLocal);
    header = context.createBuffer(sizeof(glm::uvec4), Usage::eStorageBuffer | Usage::eIndirectBuffer,
                                  Memory::DeviceLocal);
  }

  HssvOctreeBuffers octree;
  uint32_t lowestVoxel;
  Buffer ranges;  // uvec2 per edge range, rewritten every frame
  Buffer header;  // the second kernel's VkDispatchIndirectCommand and the range count
  ComputeStage rangesStage;
  ComputeStage silhouetteStage;
};

class HssvMethod final : public ShadowMethod {
 public:
  HssvMethod(const Context& context, const Scene& scene, const GBufferPass& gbuffer, StencilCounting counting,
             const EdgeAdjacency& adjacency)
      : light_(scene.light),
        adjacency_(context, adjacency),
        volumes_(context, gbuffer, &adjacency_, light_, counting, "hssv"),
        silhouetteVolume_(context, volumes_, adjacency_, light_) {
    const AdjacencyBuffers& a = adjacency_;
    const SilhouetteVolume& v = silhouetteVolume_;
    const OctreeParameters parameters = octreeParameters();
    const OctreeGeometry geometry(scene.bounds(), parameters.depth, parameters.scale);
    const std::optional<uint64_t> lowest = light_.w == 1.0f ? geometry.lowestVoxel(glm::vec3(light_)) : std::nullopt;
    if (!lowest) {
      bruteForce_ = computeStage<5>(context, shader_cssv_silhouette_comp(),
                                    {&a.instances, &a.opposites, &a.planes, &v.command(), &v.copies()},
                                    sizeof(BruteForceParameters));
      return;
    }
    path_.emplace(context, buildOctreeQuietly(adjacency, scene.bounds(), parameters), uint32_t(*lowest));
    OctreePath& p = *path_;
    maxWorkGroups_ = context.physicalDevice().getProperties().limits.maxComputeWorkGroupCount[0];
    p.rangesStage = computeStage<4>(context, shader_hssv_ranges_comp(),
                                    {&p.octree.nodeFirstGroup, &p.octree.groups, &p.ranges, &p.header},
                                    sizeof(RangesParameters));
    p.silhouetteStage = computeStage<8>(
        context, shader_hssv_silhouette_comp(),
        {&p.ranges, &p.header, &p.octree.ids, &a.instances, &a.opposites, &a.planes, &v.command(), &v.copies()},
        sizeof(SilhouetteParameters));
  }

  void record(vk::CommandBuffer cmd, uint32_t slot, StageTimer& timer, const ViewConstants& view) override {
    using Stage = vk::PipelineStageFlagBits2;
    using Access = vk::AccessFlagBits2;
    silhouetteVolume_.recordReset(cmd);
    const uint32_t perCopy = silhouetteVolume_.verticesPerCopy();
    if (path_) {
      // The previous frame's second kernel has read the ranges before they are rewritten (its
      // indirect read of the header is ordered by recordReset()).
      memoryBarrier(cmd, Stage::eComputeShader, Access::eShaderStorageRead, Stage::eComputeShader,
                    Access::eShaderStorageWrite);
      path_->rangesStage.dispatch(cmd, RangesParameters{path_->lowestVoxel, maxWorkGroups_}, 1);
      timer.mark(cmd, slot, "edge_ranges");
      memoryBarrier(cmd, Stage::eComputeShader, Access::eShaderStorageWrite,
                    Stage::eComputeShader | Stage::eDrawIndirect,
                    Access::eShaderStorageRead | Access::eIndirectCommandRead);
      const ComputeStage& s = path_->silhouetteStage;
      cmd.bindPipeline(vk::PipelineBindPoint::eCompute, *s.pipeline);
      cmd.bindDescriptorSets(vk::PipelineBindPoint::eCompute, *s.layout, 0, *s.set, {});
      cmd.pushConstants<SilhouetteParameters>(*s.layout, vk::ShaderStageFlagBits::eCompute, 0,
                                              SilhouetteParameters{light_, perCopy});
      cmd.dispatchIndirect(*path_->header.buffer, 0);
    } else if (const uint32_t count = adjacency_.instanceCount; count > 0) {
      bruteForce_.dispatch(cmd, BruteForceParameters{light_, count, perCopy}, (count + 63) / 64);
    }
    timer.mark(cmd, slot, "silhouette");
    silhouetteVolume_.record(cmd, slot, timer, view);
  }

  uint64_t memoryBytes() const override {
    uint64_t bytes = adjacency_.bytes() + volumes_.memoryBytes() + silhouetteVolume_.memoryBytes();
    if (path_) bytes += path_->octree.bytes() + path_->ranges.size + path_->header.size;
    return bytes;
  }

 private:
  glm::vec4 light_;
  AdjacencyBuffers adjacency_;
  ShadowVolumePass volumes_;
  SilhouetteVolume silhouetteVolume_;
  std::optional<OctreePath> path_;  // lights inside the octree
  uint32_t maxWorkGroups_ = 0;
  ComputeStage bruteForce_;  // the fallback
};

}  // namespace

std::unique_ptr<ShadowMethod> createHssvMethod(const Context& context, const Scene& scene, const GBufferPass& gbuffer,
                                               StencilCounting counting) {
  const DeviceFeatures& features = context.features();
  Context::require(features.subgroupBallot, "method hssv", "subgroupBallot");
  Context::require(features.subgroupArithmetic, "method hssv", "subgroupArithmetic");
  if (!(scene.light.w >= 0.0f)) throw std::invalid_argument("method hssv: the light must have w >= 0");
  return std::make_unique<HssvMethod>(context, scene, gbuffer, counting, buildAdjacency(scene));
}

}  // namespace sombra::gpu
