#include "sombra/topology/analyze.hpp"

#include <algorithm>

namespace sombra {

TopologyReport analyzeTopology(const Scene& scene, const EdgeAdjacency& adj) {
  TopologyReport r;
  r.triangles = scene.triangles.size();
  r.weldedVertices = adj.vertices.size();
  r.uniqueEdges = adj.edgeCount();
  r.degenerateTriangles = adj.degenerateTriangles.size();
  r.edgeInstances = adj.instanceCount();
  r.bounds = scene.bounds();
  for (uint32_t e = 0; e < adj.edgeCount(); ++e) {
    const uint32_t n = adj.oppositeCount(e);
    r.maxOppositeVertices = std::max<uint64_t>(r.maxOppositeVertices, n);
    if (n == 1) {
      ++r.boundaryEdges;
    } else if (n == 2) {
      ++r.manifoldEdges;
      const uint32_t k = adj.oppositeOffset[e];
      if (adj.oppositeWinding[k] == adj.oppositeWinding[k + 1]) ++r.sameWindingEdges;
    } else {
      ++r.nonManifoldEdges;
    }
  }
  return r;
}

}  // namespace sombra
