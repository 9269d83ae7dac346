#pragma once
// Topology report of a scene (`sombra info`): the counts the scenes' README lists.
#include <cstdint>

#include "sombra/scene/scene.hpp"
#include "sombra/topology/adjacency.hpp"

namespace sombra {

struct TopologyReport {
  uint64_t triangles = 0;         // as stored
  uint64_t weldedVertices = 0;    // distinct positions referenced or not
  uint64_t uniqueEdges = 0;       // over non-degenerate triangles
  uint64_t boundaryEdges = 0;     // 1 triangle
  uint64_t manifoldEdges = 0;     // 2 triangles
  uint64_t nonManifoldEdges = 0;  // more than 2
  uint64_t degenerateTriangles = 0;
  uint64_t sameWindingEdges = 0;  // 2 triangles that both traverse the edge the same way
  uint64_t edgeInstances = 0;     // after splitting at maxOppositeVertices
  uint64_t maxOppositeVertices = 0;  // largest opposite-vertex count of any edge
  Bounds bounds;
};

TopologyReport analyzeTopology(const Scene& scene, const EdgeAdjacency& adjacency);

}  // namespace sombra
