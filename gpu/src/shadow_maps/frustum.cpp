#include "shadow_maps/frustum.hpp"

#include <algorithm>

namespace sombra::gpu {
namespace {

// The 12 edges as corner pairs: near quad, far quad, and the four between them.
constexpr std::array<std::array<int, 2>, 12> kEdges = {{{0, 1}, {1, 2}, {2, 3}, {3, 0}, {4, 5}, {5, 6}, {6, 7}, {7, 4},
                                                        {0, 4}, {1, 5}, {2, 6}, {3, 7}}};

float distance(const glm::vec4& plane, const glm::vec3& p) { return glm::dot(glm::vec3(plane), p) + plane.w; }

glm::vec4 planeThrough(const glm::vec3& normal, const glm::vec3& point) {
  return glm::vec4(normal, -glm::dot(normal, point));
}

// Whether a part of segment [p, q] lies inside every plane of f (Cyrus-Beck clipping).
bool segmentInside(const Frustum& f, const glm::vec3& p, const glm::vec3& q) {
  float t0 = 0.0f, t1 = 1.0f;
  for (const glm::vec4& plane : f.planes) {
    const float dp = distance(plane, p), dq = distance(plane, q);
    if (dp < 0.0f && dq < 0.0f) return false;
    if (dp < 0.0f) t0 = std::max(t0, dp / (dp - dq));
    if (dq < 0.0f) t1 = std::min(t1, dp / (dp - dq));
    if (t0 > t1) return false;
  }
  return true;
}

// Stage one and two for the corners and edges of f against g.
bool edgesReach(const Frustum& f, const Frustum& g) {
  for (const auto& e : kEdges)
    if (segmentInside(g, f.corners[e[0]], f.corners[e[1]])) return true;
  return false;
}

}  // namespace

Frustum pyramid(const glm::vec3& apex, const glm::vec3& s, const glm::vec3& t, const glm::vec3& a, float tanHalfS,
                float tanHalfT, float far) {
  Frustum f;
  const std::array<glm::vec2, 4> signs = {glm::vec2(-1, -1), glm::vec2(1, -1), glm::vec2(1, 1), glm::vec2(-1, 1)};
  for (int i = 0; i < 4; ++i) {
    f.corners[i] = apex;
    f.corners[4 + i] = apex + far * (a + signs[i].x * tanHalfS * s + signs[i].y * tanHalfT * t);
  }
  // Side planes through the apex: inward normals a * tan - (+-s), a * tan - (+-t).
  f.planes[0] = planeThrough(tanHalfS * a + s, apex);
  f.planes[1] = planeThrough(tanHalfS * a - s, apex);
  f.planes[2] = planeThrough(tanHalfT * a + t, apex);
  f.planes[3] = planeThrough(tanHalfT * a - t, apex);
  f.planes[4] = planeThrough(a, apex);
  f.planes[5] = planeThrough(-a, apex + far * a);
  return f;
}

bool intersects(const Frustum& f, const Frustum& g) { return edgesReach(f, g) || edgesReach(g, f); }

bool mayIntersectSphere(const Frustum& f, const glm::vec3& centre, float radius) {
  for (const glm::vec4& plane : f.planes)
    if (distance(plane, centre) < -radius * glm::length(glm::vec3(plane))) return false;
  return true;
}

std::optional<Frustum> viewFrustum(const ViewConstants& view, const Bounds& bounds) {
  const glm::vec3 origin(view.origin), forward(view.forward), right(view.right), up(view.up);
  float far = 0.0f;
  for (int i = 0; i < 8; ++i) {
    const glm::vec3 corner((i & 1) ? bounds.max.x : bounds.min.x, (i & 2) ? bounds.max.y : bounds.min.y,
                           (i & 4) ? bounds.max.z : bounds.min.z);
    far = std::max(far, glm::dot(corner - origin, forward));
  }
  if (!(far > 0.0f)) return std::nullopt;
  // A margin of a thousandth keeps samples on the frustum's sides and far end inside it.
  constexpr float kMargin = 1.001f;
  return pyramid(origin, right, up, forward, view.forward.w * kMargin, view.right.w * kMargin, far * kMargin);
}

}  // namespace sombra::gpu
