#pragma once
// The depth clusters of cptsv's view-sample hierarchy (Sintorn et al. 2014, Ch. 8.2.1): under each
// level-1 cell, its samples grouped by depth slice (sombra/gpu/depth_slices.hpp), each cluster with
// its exact world-space bounds, so that a frustum decides a cell's samples a cluster at a time
// where the cell spans several surfaces. Built each frame on the GPU after the hierarchy.
#include <cstdint>
#include <vector>

#include "compute_stage.hpp"
#include "context.hpp"
#include "gbuffer/gbuffer_pass.hpp"
#include "sombra/gpu/depth_slices.hpp"
#include "view.hpp"
#include "view_samples/view_sample_cluster_layout.h"
#include "view_samples/view_sample_hierarchy.hpp"

namespace sombra::gpu {

// Bytes of one cluster and of one cell's (first, count) (view_sample_cluster_layout.h).
inline constexpr uint64_t kClusterBytes = sizeof(glsl::Cluster);
inline constexpr uint64_t kCellClusterBytes = sizeof(glsl::uvec2);
// Pooled layout: clusters per level-1 cell on average the pool holds.
inline constexpr uint64_t kPooledClustersPerCell = 4;

// Where the clusters live. Dense: B slots per level-1 cell, every cell's clusters kept. Pooled
// (the memory reduction): one pool of kPooledClustersPerCell per cell; a cell whose clusters no
// longer fit gets none and its samples are decided one by one (slower, the same mask).
struct ClusterLayout {
  bool pooled = false;
  uint64_t cells = 0;     // level-1 cells
  uint64_t capacity = 0;  // cluster slots
  uint64_t bytes() const { return cells * kCellClusterBytes + capacity * kClusterBytes + 16; }
};

// The layout for hierarchy `levels` (hierarchyLevels(), branching factor tile.x * tile.y); a
// pooled one of `poolClusters` slots, or kPooledClustersPerCell per cell where that is 0.
ClusterLayout clusterLayout(const std::vector<HierarchyLevel>& levels, bool pooled, uint64_t poolClusters = 0);

class ViewSampleClusters {
 public:
  // For the G-buffer of `gbuffer` and the hierarchy `hierarchy` (both must outlive it); `scale`:
  // the scene's largest absolute local coordinate, which the samples' boxes need (sample_bounds.glslh).
  ViewSampleClusters(const Context& context, const GBufferPass& gbuffer, const ViewSampleHierarchy& hierarchy,
                     const ClusterLayout& layout, float scale);

  // Records the build for `view` with depth slices `slicing`. Orders itself after the G-buffer
  // pass and after earlier compute reads of the clusters; on exit they are visible to compute
  // shaders.
  void record(vk::CommandBuffer cmd, const ViewConstants& view, const DepthSlicing& slicing) const;
  // The scene's moved scale for the builds recorded from now on (Session::updatePositions).
  void setScale(float scale) { scale_ = scale; }

  const Buffer& cellClusters() const { return cellClusters_; }
  const Buffer& clusters() const { return clusters_; }
  uint64_t memoryBytes() const { return cellClusters_.size + clusters_.size + pool_.size; }

 private:
  ClusterLayout layout_;
  float scale_;
  uint32_t cells_;
  uint32_t slotsPerCell_;
  Buffer cellClusters_;
  Buffer clusters_;
  Buffer pool_;
  ComputeBindings bindings_;
  SharedPipeline pipeline_{nullptr};
};

}  // namespace sombra::gpu
