#pragma once
// Closedness of a silhouette as a 1-cycle: at every vertex the multiplicities of the silhouette
// edges A->B entering it sum to those leaving it. ReferenceEdge and Robust3 decide each
// triangle's facing once and always conserve; Naive breaks it near light planes (Fig. 5.2).
#include <cstdint>

#include "sombra/silhouette/silhouette.hpp"

namespace sombra {

struct ConservationReport {
  uint64_t violatingVertices = 0;  // vertices whose in - out != 0
  int64_t totalImbalance = 0;      // sum over vertices of |in - out|
};

// The silhouette must come from this adjacency.
ConservationReport checkConservation(const EdgeAdjacency& adjacency, const Silhouette& silhouette);

}  // namespace sombra
