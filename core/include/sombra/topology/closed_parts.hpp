#pragma once
// Closed parts (docs/EXACTNESS.md, "Closed parts"): the edge-connected components of a scene that
// provably bound a volume, and per light the half of each one's triangles that the shadow
// definition never needs. A component is eligible when, over welded vertices (adjacency.hpp):
//   - every edge is used by exactly two of its triangles, traversing it in opposite directions;
//   - no triangle has collinear corners (exact);
//   - every vertex has one fan (its triangles form a single cycle around it);
//   - it does not intersect itself (CGAL's does_self_intersect, exact predicates);
//   - its signed volume (exact) is not zero; its sign is the orientation s.
// Then the winding number w of the surface is 0 on the unbounded side and s on the bounded side,
// and for a light that lies in no triangle's plane (exact orientation), every shadow the
// component casts is cast by a triangle facing the light when w(L) = min(0, s), and by one facing
// away from it when w(L) = max(0, s) (the proof is in docs/EXACTNESS.md). Triangles with two equal
// welded corners belong to no component: they never occlude.
//
// Positions are taken as they are when the analysis is made; moved geometry voids it.
#include <cstdint>
#include <memory>
#include <vector>

#include <glm/glm.hpp>

#include "sombra/scene/scene.hpp"

namespace sombra {

// Why a component is not eligible; the first failed condition in the order listed above.
enum class ClosedPartStatus : uint8_t {
  eligible,
  openEdge,             // an edge used by one triangle or by more than two
  inconsistentWinding,  // an edge used twice in the same direction
  collinearTriangle,
  nonManifoldVertex,
  selfIntersecting,
  zeroVolume,
};

const char* closedPartStatusName(ClosedPartStatus status);

struct ClosedPart {
  std::vector<uint32_t> triangles;  // scene triangle indices, ascending
  ClosedPartStatus status = ClosedPartStatus::openEdge;
  // +1: the winding normals point out of the bounded volume; -1: into it; 0 unless eligible.
  int8_t orientation = 0;
};

// Which triangles of a component a light needs.
enum class ClosedPartKeep : uint8_t {
  all,          // not eligible, or the light lies in a triangle's plane
  lightFacing,  // the light strictly on the side its winding normal points to
  facingAway,   // the light strictly on the other side
};

class ClosedParts {
 public:
  static constexpr uint32_t kNoPart = 0xffffffffu;

  // Analyses the scene's positions once (the scene must be valid, scene/validate.hpp).
  explicit ClosedParts(const Scene& scene);
  ~ClosedParts();
  ClosedParts(ClosedParts&&) noexcept;
  ClosedParts& operator=(ClosedParts&&) noexcept;

  const std::vector<ClosedPart>& parts() const;
  // Per scene triangle, the index of its part, kNoPart for a triangle with two equal welded corners.
  const std::vector<uint32_t>& partOf() const;
  uint64_t eligibleTriangleCount() const;

  // Per part, what `light` (homogeneous, as the referee takes it: w > 0 a point, w = 0 a
  // direction towards it; not the zero vector) needs of it: `all` for a part that is not eligible
  // or has a triangle whose plane holds the light (exact), else by the light's side of the part
  // (CGAL's Side_of_triangle_mesh on exact coordinates; a direction lies on the unbounded side).
  std::vector<ClosedPartKeep> keep(const glm::vec4& light) const;
  // Per scene triangle, 1 where `light` does not need it: a triangle of an eligible part whose
  // exact facing towards the light is the one keep() leaves out.
  std::vector<uint8_t> dropped(const glm::vec4& light) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace sombra
