#include "sombra/silhouette/conservation.hpp"

#include <cstdlib>
#include <vector>

#include "sombra/silhouette/encoding.hpp"

namespace sombra {

ConservationReport checkConservation(const EdgeAdjacency& adj, const Silhouette& silhouette) {
  std::vector<int64_t> balance(adj.vertices.size(), 0);  // in - out
  const uint32_t bpm = silhouette.bitsPerMultiplicity;
  for (const uint32_t value : silhouette.encoded) {
    const uint32_t e = adj.instanceEdge[decodeInstance(value, bpm)];
    const int m = decodeMultiplicity(value, bpm);
    balance[adj.edgeB[e]] += m;
    balance[adj.edgeA[e]] -= m;
  }
  ConservationReport report;
  for (const int64_t b : balance) {
    if (b == 0) continue;
    ++report.violatingVertices;
    report.totalImbalance += std::llabs(b);
  }
  return report;
}

}  // namespace sombra
