#include "sombra/octree/edge_clusters.hpp"

#include <algorithm>
#include <cmath>
#include <utility>

namespace sombra {
namespace {

constexpr uint32_t kNormalCells = 16;  // per axis of the octahedral map
constexpr uint32_t kMortonBits = 10;   // per axis of the scene's box

// Spreads the low 10 bits of v to every third bit.
uint32_t spreadBits(uint32_t v) {
  v &= 0x3FFu;
  v = (v | (v << 16)) & 0x030000FFu;
  v = (v | (v << 8)) & 0x0300F00Fu;
  v = (v | (v << 4)) & 0x030C30C3u;
  v = (v | (v << 2)) & 0x09249249u;
  return v;
}

// The cell of direction n (not zero) on a kNormalCells^2 grid of the octahedral map.
uint32_t normalCell(glm::dvec3 n) {
  n /= std::abs(n.x) + std::abs(n.y) + std::abs(n.z);
  glm::dvec2 p(n.x, n.y);
  if (n.z < 0.0)
    p = glm::dvec2((1.0 - std::abs(n.y)) * (n.x < 0.0 ? -1.0 : 1.0), (1.0 - std::abs(n.x)) * (n.y < 0.0 ? -1.0 : 1.0));
  const auto cell = [](double t) {
    return std::min(kNormalCells - 1, uint32_t(std::max(0.0, (t + 1.0) * 0.5 * kNormalCells)));
  };
  return cell(p.x) * kNormalCells + cell(p.y);
}

bool nonZero(const glm::vec4& plane) { return plane.x != 0.0f || plane.y != 0.0f || plane.z != 0.0f; }

}  // namespace

std::optional<std::array<glm::vec4, 2>> orientedPlanes(const EdgeAdjacency& adjacency, uint32_t instance) {
  const uint32_t first = adjacency.instanceFirstOpposite[instance];
  if (adjacency.instanceFirstOpposite[instance + 1] - first != 2) return std::nullopt;
  const glm::vec4& p0 = adjacency.trianglePlanes[adjacency.oppositeTriangle[first]];
  const glm::vec4& p1 = adjacency.trianglePlanes[adjacency.oppositeTriangle[first + 1]];
  if (!nonZero(p0) || !nonZero(p1)) return std::nullopt;
  glm::vec4 q0 = float(adjacency.oppositeOrder[first]) * p0, q1 = -float(adjacency.oppositeOrder[first + 1]) * p1;
  const glm::dvec3 n = glm::normalize(glm::dvec3(q0)) + glm::normalize(glm::dvec3(q1));
  if (n == glm::dvec3(0.0)) return std::nullopt;
  // The sign that makes n's largest component positive; q0 the one of the lower normal cell.
  const glm::dvec3 m = glm::abs(n);
  const int axis = m.x >= m.y && m.x >= m.z ? 0 : m.y >= m.z ? 1 : 2;
  if (n[axis] < 0.0) q0 = -q0, q1 = -q1;
  if (normalCell(glm::dvec3(q1)) < normalCell(glm::dvec3(q0))) std::swap(q0, q1);
  return std::array<glm::vec4, 2>{q0, q1};
}

EdgeClusterLayout buildEdgeClusters(const EdgeAdjacency& adjacency) {
  constexpr uint32_t kSize = EdgeClusterLayout::kClusterSize;
  glm::dvec3 low(INFINITY), high(-INFINITY);
  for (const glm::vec3& v : adjacency.vertices)
    low = glm::min(low, glm::dvec3(v)), high = glm::max(high, glm::dvec3(v));
  const glm::dvec3 scale = double((1u << kMortonBits) - 1) / glm::max(high - low, glm::dvec3(1e-300));

  struct Bounded {
    uint64_t key;
    uint32_t instance;
    std::array<glm::vec4, 2> planes;
  };
  std::vector<Bounded> bounded;
  std::vector<uint32_t> others;
  const uint32_t instanceCount = adjacency.instanceCount();
  for (uint32_t i = 0; i < instanceCount; ++i) {
    const std::optional<std::array<glm::vec4, 2>> q = orientedPlanes(adjacency, i);
    if (!q) {
      others.push_back(i);
      continue;
    }
    const uint32_t e = adjacency.instanceEdge[i];
    const glm::dvec3 mid = 0.5 * (glm::dvec3(adjacency.vertices[adjacency.edgeA[e]]) +
                                  glm::dvec3(adjacency.vertices[adjacency.edgeB[e]]));
    const glm::uvec3 cellOf(glm::clamp((mid - low) * scale, 0.0, double((1u << kMortonBits) - 1)));
    const uint32_t morton = spreadBits(cellOf.x) | spreadBits(cellOf.y) << 1 | spreadBits(cellOf.z) << 2;
    const uint64_t cells =
        normalCell(glm::dvec3((*q)[0])) * kNormalCells * kNormalCells + normalCell(glm::dvec3((*q)[1]));
    bounded.push_back({cells << 30 | morton, i, *q});
  }
  std::sort(bounded.begin(), bounded.end(), [](const Bounded& a, const Bounded& b) {
    return a.key != b.key ? a.key < b.key : a.instance < b.instance;
  });

  EdgeClusterLayout layout;
  layout.boundedClusters = uint32_t((bounded.size() + kSize - 1) / kSize);
  const uint32_t otherClusters = uint32_t((others.size() + kSize - 1) / kSize);
  layout.slots.assign(size_t{layout.boundedClusters + otherClusters} * kSize, EdgeClusterLayout::kNoInstance);
  layout.planes.assign(size_t{layout.boundedClusters} * kSize * 2, glm::vec4(0.0f));
  layout.bounds.resize(size_t{layout.boundedClusters} * 4);
  for (size_t k = 0; k < bounded.size(); ++k) {
    const uint32_t i = bounded[k].instance, first = adjacency.instanceFirstOpposite[i];
    layout.slots[k] = i << 2 | uint32_t(adjacency.oppositeOrder[first] < 0) << 1 |
                      uint32_t(adjacency.oppositeOrder[first + 1] < 0);
    for (uint32_t j = 0; j < 2; ++j)
      layout.planes[2 * k + j] = adjacency.trianglePlanes[adjacency.oppositeTriangle[first + j]];
    glm::vec4* box = &layout.bounds[k / kSize * 4];
    const std::array<glm::vec4, 2>& q = bounded[k].planes;
    for (int j = 0; j < 2; ++j) {
      box[2 * j] = k % kSize == 0 ? q[j] : glm::min(box[2 * j], q[j]);
      box[2 * j + 1] = k % kSize == 0 ? q[j] : glm::max(box[2 * j + 1], q[j]);
    }
  }
  for (size_t k = 0; k < others.size(); ++k) layout.slots[size_t{layout.boundedClusters} * kSize + k] = others[k] << 2;
  return layout;
}

}  // namespace sombra
