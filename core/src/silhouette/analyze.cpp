#include "sombra/silhouette/analyze.hpp"

#include <cstdlib>

#include "sombra/silhouette/edge_planes.hpp"
#include "sombra/silhouette/encoding.hpp"

namespace sombra {

SilhouetteReport analyzeSilhouette(const EdgeAdjacency& adj, const Silhouette& silhouette) {
  SilhouetteReport r;
  r.instances = adj.instanceCount();
  r.silhouetteInstances = silhouette.encoded.size();
  const uint32_t bpm = silhouette.bitsPerMultiplicity;
  uint32_t previousEdge = UINT32_MAX;
  for (const uint32_t value : silhouette.encoded) {
    const int m = decodeMultiplicity(value, bpm);
    r.sumAbsMultiplicity += static_cast<uint64_t>(std::abs(m));
    ++r.histogram[m];
    // Instances of an edge are consecutive and the silhouette ascends, so edges come in order.
    const uint32_t e = adj.instanceEdge[decodeInstance(value, bpm)];
    if (e != previousEdge) ++r.silhouetteEdges;
    previousEdge = e;
  }
  return r;
}

uint64_t kernelBytesRead(const EdgeAdjacency& adj, MultiplicityAlgorithm algorithm) {
  const uint64_t instances = adj.instanceCount();
  if (algorithm == MultiplicityAlgorithm::ReferenceEdge) {
    const uint64_t slots = maxOppositesPerInstance(adj);
    const uint64_t blocks = (instances + EdgePlanes::kLanes - 1) / EdgePlanes::kLanes;
    return blocks * slots * 4 * EdgePlanes::kLanes * sizeof(float);
  }
  // Per instance: its edge and first opposite slot, the edge's two vertex indices and positions;
  // per opposite slot: the vertex index and its position.
  const uint64_t opposites = adj.oppositeVertex.size();
  return instances * (2 * sizeof(uint32_t) + 2 * sizeof(uint32_t) + 2 * sizeof(glm::vec3)) +
         opposites * (sizeof(uint32_t) + sizeof(glm::vec3));
}

}  // namespace sombra
