#pragma once
// Convex frusta and the two-stage frustum-frustum test of the efficient frustum culling (thesis
// Sec. 4.1, Fig. 4.2), with the sphere test of object culling.
#include <array>
#include <optional>

#include <glm/glm.hpp>

#include "sombra/scene/scene.hpp"
#include "view.hpp"

namespace sombra::gpu {

struct Frustum {
  std::array<glm::vec3, 8> corners;  // near quad, then far quad, in the same order
  std::array<glm::vec4, 6> planes;   // inside: dot(xyz, p) + w >= 0
};

// The pyramid from `apex` along unit axis `a` with half extents tanHalf * distance along the unit
// axes s and t, cut at distance `far` along a (its near quad is the apex).
Frustum pyramid(const glm::vec3& apex, const glm::vec3& s, const glm::vec3& t, const glm::vec3& a, float tanHalfS,
                float tanHalfT, float far);

// Whether the frusta share a point: a corner of one inside the other, or an edge of one crossing
// the other's planes, tested both ways. Exact for convex solids up to rounding.
bool intersects(const Frustum& f, const Frustum& g);

// False only when the sphere lies entirely outside one of the planes (conservative).
bool mayIntersectSphere(const Frustum& f, const glm::vec3& centre, float radius);

// The part of `view`'s frustum where the samples of a scene within `bounds` can be: from the
// camera to the farthest corner of the bounds, slightly enlarged; none when the bounds lie
// behind the camera.
std::optional<Frustum> viewFrustum(const ViewConstants& view, const Bounds& bounds);

}  // namespace sombra::gpu
