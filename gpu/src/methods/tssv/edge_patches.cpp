#include "methods/tssv/edge_patches.hpp"

#include <algorithm>

namespace sombra::gpu {

uint32_t maxPatchOpposites(uint32_t maxTessellationLevel) { return (maxTessellationLevel + 1) / 2; }

std::vector<glm::uvec4> edgePatches(const EdgeAdjacency& adjacency, uint32_t maxOpposites) {
  std::vector<glm::uvec4> patches;
  patches.reserve(adjacency.instanceCount());
  for (uint32_t i = 0; i < adjacency.instanceCount(); ++i) {
    const uint32_t e = adjacency.instanceEdge[i];
    const uint32_t end = adjacency.instanceFirstOpposite[i + 1];
    for (uint32_t first = adjacency.instanceFirstOpposite[i]; first < end; first += maxOpposites)
      patches.emplace_back(adjacency.edgeA[e], adjacency.edgeB[e], first, std::min(maxOpposites, end - first));
  }
  return patches;
}

}  // namespace sombra::gpu
