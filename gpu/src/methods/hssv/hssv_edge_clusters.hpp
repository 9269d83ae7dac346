#pragma once
// hssv's edge clusters (--hssv-hierarchy clusters) on the GPU: the layout of
// sombra/octree/edge_clusters.hpp (its build and the proof of its bound) uploaded, and the list of
// the clusters not skipped that hssv_cluster_list.comp.glsl writes every frame for
// hssv_clusters.comp.glsl.
#include <cstdint>

#include "context.hpp"
#include "sombra/octree/edge_clusters.hpp"
#include "sombra/topology/adjacency.hpp"

namespace sombra::gpu {

// The layout on the GPU (uploaded, waits for the copies), and the list the first kernel writes
// every frame.
struct HssvEdgeClusters {
  HssvEdgeClusters(const Context& context, const EdgeAdjacency& adjacency);

  uint32_t clusterCount = 0;
  uint32_t boundedClusters = 0;
  Buffer slots;   // uint per slot (EdgeClusterLayout::slots)
  Buffer planes;  // 2 vec4 per slot of a bounded cluster (EdgeClusterLayout::planes)
  Buffer bounds;  // 4 vec4 per bounded cluster (EdgeClusterLayout::bounds)
  Buffer list;    // uint per cluster: the clusters not skipped for the frame's light, in any order
  // The second kernel's VkDispatchIndirectCommand (its x the list's length, at most the limit the
  // first kernel is given), then the list's length
  Buffer header;

  uint64_t bytes() const { return slots.size + planes.size + bounds.size + list.size + header.size; }
};

}  // namespace sombra::gpu
