#pragma once
// The view-sample hierarchy as Sintorn et al. 2014 build it for cptsv (Ch. 3.2.2, 8.2.1): each
// tile's samples grouped by depth slice into clusters, each cluster keyed by the Morton code of
// its tile's column and row and its slice, the clusters sorted by key on the GPU (a radix sort of
// eight-bit digits), and above them one node per B consecutive clusters, then per B consecutive
// nodes, up to a root. Unlike the tile hierarchy (view_sample_hierarchy.hpp), whose cells are
// screen tiles at every level, every level here separates depths. The same level table and box
// image as the tile hierarchy, each level a row of nodes (tile B x 1 above the clusters), so that
// ptsv's traversal walks both alike; the sizes of the levels follow the frame, written on the GPU.
#include <cstdint>
#include <vector>

#include "compute_stage.hpp"
#include "context.hpp"
#include "gbuffer/gbuffer_pass.hpp"
#include "sombra/gpu/depth_slices.hpp"
#include "view.hpp"
#include "view_samples/view_sample_hierarchy.hpp"

namespace sombra::gpu {

// The levels for a width x height view and branching factor `branching` (kBranchingFactors), each
// at its most nodes: level 0 the samples, level 1 a cluster per sample (the most a view can have),
// its tile the level-1 tile of hierarchyLevels(); above, ceil(nodes below / B) nodes, up to one.
std::vector<HierarchyLevel> keyHierarchyLevels(uint32_t width, uint32_t height, uint32_t branching);

// Bytes of the build's buffers and images for `levels` (keyHierarchyLevels()) besides the level
// table and the boxes: the clusters in their slots and in key order, the sort's keys, values and
// counts, a slot per pixel and a place per slot.
uint64_t keyHierarchyBuildBytes(const std::vector<HierarchyLevel>& levels);
// The rows and bytes of the slot image (rgba32ui, view_sample_key_build.glslh) for `levels`.
uint64_t keySlotImageRows(const std::vector<HierarchyLevel>& levels);
uint64_t keySlotImageBytes(const std::vector<HierarchyLevel>& levels);

class ViewSampleKeyHierarchy {
 public:
  // For the G-buffer of `gbuffer` (which must outlive it), branching factor `branching`; `scale`:
  // the scene's largest absolute local coordinate, which the samples' boxes need (sample_bounds.glslh).
  ViewSampleKeyHierarchy(const Context& context, const GBufferPass& gbuffer, uint32_t branching, float scale);

  // Records the build for `view` with depth slices `slicing`. Orders itself after the G-buffer
  // pass and after earlier compute reads of its buffers and boxes; on exit they are visible to
  // compute shaders, the box image in the general layout.
  void record(vk::CommandBuffer cmd, const ViewConstants& view, const DepthSlicing& slicing) const;
  // The scene's moved scale for the builds recorded from now on (Session::updatePositions).
  void setScale(float scale) { scale_ = scale; }

  const std::vector<HierarchyLevel>& levels() const { return levels_; }
  uint32_t topLevel() const { return uint32_t(levels_.size()) - 1; }
  const Buffer& levelBuffer() const { return levelBuffer_; }
  vk::ImageView boxes() const { return *boxes_.view; }
  // The clusters in key order (KeyCluster, view_sample_key_cluster_layout.h), the nodes of level 1;
  // per pixel (r32ui) the slot of its sample's cluster, and per slot its place in key order.
  const Buffer& sortedClusters() const { return sortedClusters_; }
  vk::ImageView pixelSlots() const { return *pixelSlots_.view; }
  const Buffer& places() const { return places_; }
  uint64_t memoryBytes() const;

 private:
  const GBufferPass& gbuffer_;
  float scale_;
  uint32_t branching_;
  std::vector<HierarchyLevel> levels_;
  uint32_t tiles_;  // level-1 tiles of the view
  Buffer levelBuffer_;
  Image boxes_;
  Image slots_;
  Buffer sortedClusters_;
  Image pixelSlots_;
  Buffer places_;
  Buffer control_;
  Image sort_;
  Buffer counts_;
  ComputeBindings bindings_;
  SharedPipeline clustersPipeline_{nullptr};
  SharedPipeline countPipeline_{nullptr};
  SharedPipeline scanPipeline_{nullptr};
  SharedPipeline scatterPipeline_{nullptr};
  SharedPipeline levelsPipeline_{nullptr};
  SharedPipeline placePipeline_{nullptr};
  SharedPipeline boxesPipeline_{nullptr};
};

}  // namespace sombra::gpu
