// Robust multiplicity (Ch. 5.1, Alg. 5): an opposite vertex O of A->B counts only if the three
// edges of the triangle A B O, each tested against its own light plane, agree on its facing.
// Each edge is tested with its vertices sorted by welded index (the Alg. 8 order), so every edge
// of the triangle repeats exactly the same three computations and reaches the same verdict.
#include <utility>

#include "kernels.hpp"
#include "light_plane.hpp"
#include "sombra/silhouette/encoding.hpp"

namespace sombra::kernels {
namespace {

// CalcEdgeSingleOvMultiplicity: the multiplicity of v1->v2 (welded indices) from opposite vertex ov.
int edgeSingleOvMultiplicity(const EdgeAdjacency& adj, uint32_t v1, uint32_t v2, uint32_t ov,
                             const glm::vec4& light) {
  const bool swapped = v1 > v2;
  if (swapped) std::swap(v1, v2);
  const int m = sideOfLightPlane(lightPlane(adj.vertices[v1], adj.vertices[v2], light), adj.vertices[ov]);
  return swapped ? -m : m;
}

}  // namespace

void robust3Multiplicities(const EdgeAdjacency& adj, const glm::vec4& light, uint32_t bpm,
                           std::vector<uint32_t>& out) {
  for (uint32_t i = 0; i < adj.instanceCount(); ++i) {
    const uint32_t e = adj.instanceEdge[i];
    const uint32_t a = adj.edgeA[e], b = adj.edgeB[e];
    int m = 0;
    for (uint32_t k = adj.instanceFirstOpposite[i]; k < adj.instanceFirstOpposite[i + 1]; ++k) {
      const uint32_t o = adj.oppositeVertex[k];
      // The triangle's three edges in its cyclic order A -> B -> O.
      const int ab = edgeSingleOvMultiplicity(adj, a, b, o, light);
      const int bo = edgeSingleOvMultiplicity(adj, b, o, a, light);
      const int oa = edgeSingleOvMultiplicity(adj, o, a, b, light);
      if (ab == bo && bo == oa) m += ab;
    }
    if (m != 0) out.push_back(encodeEdge(i, m, bpm));
  }
}

}  // namespace sombra::kernels
