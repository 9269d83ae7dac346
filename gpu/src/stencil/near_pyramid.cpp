#include "stencil/near_pyramid.hpp"

#include <algorithm>

namespace sombra::gpu {
namespace {

constexpr int kConePieces = 40;

// Whether the welded edge a b has a side towards `light` (near_pyramid.hpp). Edges are sorted by
// their smaller, then their larger welded vertex.
bool hasSide(const EdgeAdjacency& adjacency, uint32_t a, uint32_t b, const glm::vec4& light) {
  if (a == b) return false;
  if (a > b) std::swap(a, b);
  const auto first = std::lower_bound(adjacency.edgeA.begin(), adjacency.edgeA.end(), a);
  const auto last = std::upper_bound(first, adjacency.edgeA.end(), a);
  const auto begin = adjacency.edgeB.begin() + (first - adjacency.edgeA.begin());
  const auto end = adjacency.edgeB.begin() + (last - adjacency.edgeA.begin());
  const auto found = std::lower_bound(begin, end, b);
  if (found == end || *found != b) return false;
  const auto e = uint32_t(found - adjacency.edgeB.begin());
  const uint32_t o0 = adjacency.oppositeOffset[e], o1 = adjacency.oppositeOffset[e + 1];
  const auto term = [&](uint32_t k) {
    return int(adjacency.oppositeOrder[k]) * facing(adjacency.trianglePlanes[adjacency.oppositeTriangle[k]], light);
  };
  if (o1 - o0 == 2) return term(o0) + term(o0 + 1) != 0;
  for (uint32_t k = o0; k < o1; ++k)
    if (term(k) != 0) return true;
  return false;
}

}  // namespace

bool volumeSidesMayReachCamera(const Scene& scene, const TriangleTree& tree, const EdgeAdjacency& adjacency,
                               const glm::vec3& eye, float reach, const glm::vec4& light) {
  const auto counts = [&](uint32_t triangle, uint32_t corner) {
    const glm::uvec3& t = scene.triangles[triangle];
    return hasSide(adjacency, adjacency.weldedIndex[t[corner]], adjacency.weldedIndex[t[(corner + 1) % 3]], light);
  };
  const glm::dvec3 c(eye);
  const double r(reach);
  if (light.w == 0.0f) return tree.edgeNear(c, glm::dvec4(glm::dvec3(light), 0.0), r, counts);
  const glm::dvec3 l = glm::dvec3(light) / double(light.w);
  double s = 0.0, radius = r;
  for (int k = 0; k < kConePieces; ++k) {
    const double next = 1.0 - 0.5 * (1.0 - s);
    if (tree.edgeNear(c + s * (l - c), glm::dvec4(c + next * (l - c), 1.0), radius, counts)) return true;
    s = next;
    radius *= 0.5;
  }
  return false;
}

}  // namespace sombra::gpu
