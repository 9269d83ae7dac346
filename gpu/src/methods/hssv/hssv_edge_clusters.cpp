#include "methods/hssv/hssv_edge_clusters.hpp"

#include <algorithm>

#include "compute_stage.hpp"

namespace sombra::gpu {

HssvEdgeClusters::HssvEdgeClusters(const Context& context, const EdgeAdjacency& adjacency) {
  const EdgeClusterLayout layout = buildEdgeClusters(adjacency);
  clusterCount = layout.clusterCount();
  boundedClusters = layout.boundedClusters;
  slots = uploadStorage(context, layout.slots, {}, "hssv edge cluster slots");
  planes = uploadStorage(context, layout.planes, {}, "hssv edge cluster planes");
  bounds = uploadStorage(context, layout.bounds, {}, "hssv edge cluster bounds");
  using Usage = vk::BufferUsageFlagBits;
  list = context.createBuffer(vk::DeviceSize(std::max(clusterCount, 1u)) * sizeof(uint32_t), Usage::eStorageBuffer,
                              Memory::DeviceLocal);
  header = context.createBuffer(sizeof(glm::uvec4),
                                Usage::eStorageBuffer | Usage::eIndirectBuffer | Usage::eTransferDst,
                                Memory::DeviceLocal);
}

}  // namespace sombra::gpu
