#pragma once
// What a silhouette holds and what extracting it costs.
#include <cstdint>
#include <map>

#include "sombra/silhouette/silhouette.hpp"

namespace sombra {

struct SilhouetteReport {
  uint64_t instances = 0;             // edge instances tested
  uint64_t silhouetteInstances = 0;   // instances with multiplicity != 0
  uint64_t silhouetteEdges = 0;       // unique edges with at least one such instance
  uint64_t sumAbsMultiplicity = 0;    // side quads to draw
  std::map<int, uint64_t> histogram;  // multiplicity -> instances, non-zero multiplicities only
};

// The silhouette must come from this adjacency.
SilhouetteReport analyzeSilhouette(const EdgeAdjacency& adjacency, const Silhouette& silhouette);

// Bytes one extraction loads, each load counted once (caches ignored): for ReferenceEdge the
// plane data (EdgePlanes::bytes()); for Naive and Robust3 the instance, edge and opposite-vertex
// indices and the positions of every vertex they test.
uint64_t kernelBytesRead(const EdgeAdjacency& adjacency, MultiplicityAlgorithm algorithm);

}  // namespace sombra
