#include "sombra/topology/closed_parts.hpp"

#include <algorithm>
#include <array>
#include <unordered_map>
#include <utility>
#include <numeric>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Gmpq.h>
#include <CGAL/Interval_nt.h>
#include <CGAL/Polygon_mesh_processing/self_intersections.h>

#include "sombra/topology/adjacency.hpp"
#include "topology/closed_parts_impl.hpp"

namespace sombra {

namespace {

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Mesh = CGAL::Surface_mesh<Kernel::Point_3>;

struct UnionFind {
  std::vector<uint32_t> parent;
  explicit UnionFind(size_t n) : parent(n) { std::iota(parent.begin(), parent.end(), 0u); }
  uint32_t find(uint32_t i) {
    while (parent[i] != i) i = parent[i] = parent[parent[i]];
    return i;
  }
  void join(uint32_t a, uint32_t b) { parent[find(a)] = find(b); }
};

// Conditions are checked in ClosedPartStatus order; a part keeps the first one it fails.
void fail(ClosedPart& part, ClosedPartStatus status) {
  if (part.status == ClosedPartStatus::eligible || status < part.status) part.status = status;
}

// The sum of det(a - o, b - o, c - o) over the part's triangles: six times its signed volume.
template <typename Number>
Number volumeSum(const std::vector<glm::vec3>& positions, const std::vector<glm::uvec3>& triangles,
                 const std::vector<uint32_t>& part) {
  const glm::vec3 o = positions[triangles[part.front()][0]];
  Number sum(0);
  for (uint32_t t : part) {
    std::array<std::array<Number, 3>, 3> m;
    for (int c = 0; c < 3; ++c)
      for (int k = 0; k < 3; ++k) m[c][k] = Number(double(positions[triangles[t][c]][k])) - Number(double(o[k]));
    sum += m[0][0] * (m[1][1] * m[2][2] - m[1][2] * m[2][1]) - m[0][1] * (m[1][0] * m[2][2] - m[1][2] * m[2][0]) +
           m[0][2] * (m[1][0] * m[2][1] - m[1][1] * m[2][0]);
  }
  return sum;
}

// Its exact sign: in intervals, again in rationals when the interval holds 0.
int volumeSign(const std::vector<glm::vec3>& positions, const std::vector<glm::uvec3>& triangles,
               const std::vector<uint32_t>& part) {
  {
    const CGAL::Interval_nt<false>::Protector protect;
    const auto sum = volumeSum<CGAL::Interval_nt<false>>(positions, triangles, part);
    if (sum.inf() > 0.0) return 1;
    if (sum.sup() < 0.0) return -1;
  }
  return int(CGAL::sign(volumeSum<CGAL::Gmpq>(positions, triangles, part)));
}

// The conditions after the vertex fans, for a part that passed those: embedded, with a volume.
// Returns the exact surface of a part found eligible.
std::unique_ptr<ExactSurface> checkSurface(const std::vector<glm::vec3>& positions,
                                           const std::vector<glm::uvec3>& triangles, const EdgeAdjacency& adj,
                                           ClosedPart& part) {
  Mesh mesh;
  std::unordered_map<uint32_t, Mesh::Vertex_index> vertexOf;
  std::vector<uint32_t> welded;
  for (uint32_t t : part.triangles) {
    std::array<Mesh::Vertex_index, 3> v;
    for (int c = 0; c < 3; ++c) {
      const uint32_t w = adj.weldedIndex[triangles[t][c]];
      auto [it, added] = vertexOf.try_emplace(w);
      if (added) {
        const glm::vec3& p = adj.vertices[w];
        it->second = mesh.add_vertex(Kernel::Point_3(p.x, p.y, p.z));
        welded.push_back(w);
      }
      v[c] = it->second;
    }
    // The edge and fan conditions leave nothing for Surface_mesh to refuse; it checks again.
    if (mesh.add_face(v[0], v[1], v[2]) == Mesh::null_face()) {
      fail(part, ClosedPartStatus::nonManifoldVertex);
      return nullptr;
    }
  }
  if (CGAL::Polygon_mesh_processing::does_self_intersect(mesh)) {
    fail(part, ClosedPartStatus::selfIntersecting);
    return nullptr;
  }
  part.orientation = int8_t(volumeSign(positions, triangles, part.triangles));
  if (part.orientation == 0) {
    fail(part, ClosedPartStatus::zeroVolume);
    return nullptr;
  }
  auto surface = std::make_unique<ExactSurface>();
  std::unordered_map<uint32_t, ExactMesh::Vertex_index> exactOf;
  for (uint32_t w : welded) {
    const glm::vec3& p = adj.vertices[w];
    exactOf[w] = surface->mesh.add_vertex(ExactKernel::Point_3(p.x, p.y, p.z));
  }
  for (uint32_t t : part.triangles)
    surface->mesh.add_face(exactOf[adj.weldedIndex[triangles[t][0]]], exactOf[adj.weldedIndex[triangles[t][1]]],
                           exactOf[adj.weldedIndex[triangles[t][2]]]);
  surface->side = std::make_unique<ExactSide>(surface->mesh);
  return surface;
}

}  // namespace

const char* closedPartStatusName(ClosedPartStatus status) {
  switch (status) {
    case ClosedPartStatus::eligible: return "eligible";
    case ClosedPartStatus::openEdge: return "open-edge";
    case ClosedPartStatus::inconsistentWinding: return "inconsistent-winding";
    case ClosedPartStatus::collinearTriangle: return "collinear-triangle";
    case ClosedPartStatus::nonManifoldVertex: return "non-manifold-vertex";
    case ClosedPartStatus::selfIntersecting: return "self-intersecting";
    case ClosedPartStatus::zeroVolume: return "zero-volume";
  }
  return "unknown";
}

ClosedParts::ClosedParts(const Scene& scene) : impl_(std::make_unique<Impl>()) {
  Impl& m = *impl_;
  m.positions = scene.positions;
  m.triangles = scene.triangles;
  const EdgeAdjacency adj = buildAdjacency(scene);
  const auto triangleCount = uint32_t(scene.triangles.size());

  // Parts: triangles joined through shared edges (triangles with two equal welded corners have
  // no edges and no part).
  UnionFind joined(triangleCount);
  for (uint32_t e = 0; e < adj.edgeCount(); ++e)
    for (uint32_t o = adj.oppositeOffset[e] + 1; o < adj.oppositeOffset[e + 1]; ++o)
      joined.join(adj.oppositeTriangle[o], adj.oppositeTriangle[adj.oppositeOffset[e]]);
  m.partOf.assign(triangleCount, kNoPart);
  std::vector<uint32_t> partOfRoot(triangleCount, kNoPart);
  for (uint32_t t = 0; t < triangleCount; ++t) {
    if (adj.windingSign[t] == 0) continue;
    uint32_t& part = partOfRoot[joined.find(t)];
    if (part == kNoPart) {
      part = uint32_t(m.parts.size());
      m.parts.push_back({{}, ClosedPartStatus::eligible, 0});
    }
    m.partOf[t] = part;
    m.parts[part].triangles.push_back(t);
  }

  // Edges: exactly two uses, in opposite directions.
  for (uint32_t e = 0; e < adj.edgeCount(); ++e) {
    const uint32_t first = adj.oppositeOffset[e];
    ClosedPart& part = m.parts[m.partOf[adj.oppositeTriangle[first]]];
    if (adj.oppositeCount(e) != 2) fail(part, ClosedPartStatus::openEdge);
    else if (adj.oppositeWinding[first] == adj.oppositeWinding[first + 1])
      fail(part, ClosedPartStatus::inconsistentWinding);
  }

  // Triangles: corners not collinear (distinct welded corners may still be).
  for (uint32_t t = 0; t < triangleCount; ++t) {
    if (m.partOf[t] == kNoPart) continue;
    std::array<Kernel::Point_3, 3> p;
    for (int c = 0; c < 3; ++c) {
      const glm::vec3& v = scene.positions[scene.triangles[t][c]];
      p[c] = Kernel::Point_3(v.x, v.y, v.z);
    }
    if (CGAL::collinear(p[0], p[1], p[2])) fail(m.parts[m.partOf[t]], ClosedPartStatus::collinearTriangle);
  }

  // Vertices: the corners of a vertex joined through the edges at it form one fan. Corner 3 t + c
  // is corner c of triangle t.
  UnionFind fans(size_t(triangleCount) * 3);
  auto cornerAt = [&](uint32_t t, uint32_t welded) {
    const glm::uvec3& tri = scene.triangles[t];
    const int c = adj.weldedIndex[tri[0]] == welded ? 0 : adj.weldedIndex[tri[1]] == welded ? 1 : 2;
    return 3 * t + uint32_t(c);
  };
  for (uint32_t e = 0; e < adj.edgeCount(); ++e) {
    if (adj.oppositeCount(e) != 2) continue;
    const uint32_t t0 = adj.oppositeTriangle[adj.oppositeOffset[e]];
    const uint32_t t1 = adj.oppositeTriangle[adj.oppositeOffset[e] + 1];
    for (uint32_t v : {adj.edgeA[e], adj.edgeB[e]}) fans.join(cornerAt(t0, v), cornerAt(t1, v));
  }
  // One fan per vertex and part: a vertex where parts touch has a fan in each.
  std::vector<std::pair<uint32_t, uint32_t>> fanRoots;  // (welded vertex, part) of each fan
  for (uint32_t t = 0; t < triangleCount; ++t) {
    if (m.partOf[t] == kNoPart) continue;
    for (uint32_t c = 0; c < 3; ++c)
      if (fans.find(3 * t + c) == 3 * t + c) fanRoots.emplace_back(adj.weldedIndex[scene.triangles[t][c]], m.partOf[t]);
  }
  std::sort(fanRoots.begin(), fanRoots.end());
  for (size_t i = 1; i < fanRoots.size(); ++i)
    if (fanRoots[i] == fanRoots[i - 1]) fail(m.parts[fanRoots[i].second], ClosedPartStatus::nonManifoldVertex);

  m.surfaces.resize(m.parts.size());
  for (size_t i = 0; i < m.parts.size(); ++i)
    if (m.parts[i].status == ClosedPartStatus::eligible)
      m.surfaces[i] = checkSurface(m.positions, m.triangles, adj, m.parts[i]);
}

ClosedParts::~ClosedParts() = default;
ClosedParts::ClosedParts(ClosedParts&&) noexcept = default;
ClosedParts& ClosedParts::operator=(ClosedParts&&) noexcept = default;

const std::vector<ClosedPart>& ClosedParts::parts() const { return impl_->parts; }
const std::vector<uint32_t>& ClosedParts::partOf() const { return impl_->partOf; }

uint64_t ClosedParts::eligibleTriangleCount() const {
  uint64_t count = 0;
  for (const ClosedPart& part : impl_->parts)
    if (part.status == ClosedPartStatus::eligible) count += part.triangles.size();
  return count;
}

}  // namespace sombra
