// Kim's multiplicity (Alg. 4): every edge tests its opposite vertices against its own light plane.
// The three edges of a triangle decide its facing separately, so near a light plane they can
// disagree and the silhouette stops being closed (Fig. 5.2): kept as the baseline that shows it.
#include "kernels.hpp"
#include "light_plane.hpp"
#include "sombra/silhouette/encoding.hpp"

namespace sombra::kernels {

void naiveMultiplicities(const EdgeAdjacency& adj, const glm::vec4& light, uint32_t bpm,
                         std::vector<uint32_t>& out) {
  for (uint32_t i = 0; i < adj.instanceCount(); ++i) {
    const uint32_t e = adj.instanceEdge[i];
    const glm::vec4 plane = lightPlane(adj.vertices[adj.edgeA[e]], adj.vertices[adj.edgeB[e]], light);
    int m = 0;
    for (uint32_t k = adj.instanceFirstOpposite[i]; k < adj.instanceFirstOpposite[i + 1]; ++k)
      m += sideOfLightPlane(plane, adj.vertices[adj.oppositeVertex[k]]);
    if (m != 0) out.push_back(encodeEdge(i, m, bpm));
  }
}

}  // namespace sombra::kernels
