#pragma once
// Point lights placed exactly on a scene's visible geometry (inside a triangle, on an edge, on a
// vertex) for the light-plane rule of reference/shadow_tracer.hpp, and the scenes to put them in.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "reference/exact_segment.hpp"
#include "sombra/image/gbuffer.hpp"
#include "sombra/reference/light_facing.hpp"
#include "sombra/scene/scene.hpp"
#include "sombra/topology/adjacency.hpp"

namespace sombra::test {

struct GeometryLight {
  std::string where;  // "in a face", "on an edge" or "on a vertex"
  glm::vec4 light;
  uint32_t triangle = 0;  // the visible triangle it lies on
};

// Corner bounds of every triangle: the cheap test before an exact one.
struct TriangleBoxes {
  explicit TriangleBoxes(const Scene& scene) : low(scene.triangles.size()), high(scene.triangles.size()) {
    for (size_t t = 0; t < scene.triangles.size(); ++t) {
      const glm::uvec3& i = scene.triangles[t];
      low[t] = glm::min(glm::min(scene.positions[i.x], scene.positions[i.y]), scene.positions[i.z]);
      high[t] = glm::max(glm::max(scene.positions[i.x], scene.positions[i.y]), scene.positions[i.z]);
    }
  }
  bool overlaps(size_t t, const glm::vec3& lo, const glm::vec3& hi) const {
    return glm::all(glm::lessThanEqual(low[t], hi)) && glm::all(glm::lessThanEqual(lo, high[t]));
  }
  std::vector<glm::vec3> low, high;
};

inline std::array<glm::vec3, 3> corners(const Scene& scene, size_t t) {
  const glm::uvec3& i = scene.triangles[t];
  return {scene.positions[i.x], scene.positions[i.y], scene.positions[i.z]};
}

inline int facingOf(const Scene& scene, size_t t, const glm::vec4& light) {
  const auto c = corners(scene, t);
  return facing(trianglePlane(c[0], c[1], c[2]), light);
}

// A light at x is clean when every triangle that holds x exactly (closed) has facing 0 at it:
// there the rule and the exact geometry agree that the segment only touches those triangles at
// its excluded end. (A float plane can miss a point that lies exactly on the triangle, e.g. a
// vertex of a tilted one; such lights are not used.)
inline bool isClean(const Scene& scene, const TriangleBoxes& boxes, const glm::vec3& x) {
  for (size_t t = 0; t < scene.triangles.size(); ++t) {
    if (!boxes.overlaps(t, x, x)) continue;
    const auto c = corners(scene, t);
    if (inClosedTriangle(x, c[0], c[1], c[2]) && facingOf(scene, t, glm::vec4(x, 1.0f)) != 0) return false;
  }
  return true;
}

// x on the segment (u, w), ends included, exactly.
inline bool onSegment(const glm::vec3& x, const glm::vec3& u, const glm::vec3& w) {
  for (int i = 0; i < 3; ++i) {
    const int j = (i + 1) % 3;
    const Expansion cross = (Expansion(w[i]) - Expansion(u[i])) * (Expansion(x[j]) - Expansion(u[j])) -
                            (Expansion(w[j]) - Expansion(u[j])) * (Expansion(x[i]) - Expansion(u[i]));
    if (cross.sign() != 0) return false;
  }
  return glm::all(glm::lessThanEqual(glm::min(u, w), x)) && glm::all(glm::lessThanEqual(x, glm::max(u, w)));
}

// The centroid of triangle t rounded to float, moved by up to 64 ulps along the axis of the
// plane's largest component until facing() is 0 there, if it then projects strictly inside t.
inline bool faceLight(const Scene& scene, size_t t, glm::vec3& light) {
  const auto c = corners(scene, t);
  const glm::vec4 plane = trianglePlane(c[0], c[1], c[2]);
  if (plane == glm::vec4(0.0f)) return false;
  const glm::vec3 centroid((glm::dvec3(c[0]) + glm::dvec3(c[1]) + glm::dvec3(c[2])) / 3.0);
  const glm::vec3 n = glm::abs(glm::vec3(plane));
  const int axis = n.x >= n.y && n.x >= n.z ? 0 : n.y >= n.z ? 1 : 2;
  for (int step = 0; step <= 128; ++step) {
    glm::vec3 x = centroid;
    // 0, +1, -1, +2, -2, ... ulps
    const int ulps = (step + 1) / 2 * (step % 2 ? 1 : -1);
    for (int k = 0; k < std::abs(ulps); ++k)
      x[axis] = std::nextafter(x[axis], ulps > 0 ? std::numeric_limits<float>::infinity()
                                                 : -std::numeric_limits<float>::infinity());
    if (facing(plane, glm::vec4(x, 1.0f)) != 0) continue;
    // Strictly inside, in the exact plane or (facing 0 all the same) next to it.
    if (projectedSide(x, c[0], c[1], c[2]) != 1) return false;
    light = x;
    return true;
  }
  return false;
}

// Triangles by how many pixels of `visible` show them, most first.
inline std::vector<uint32_t> byVisibility(const GBuffer& visible, size_t triangleCount) {
  std::vector<uint32_t> pixels(triangleCount, 0);
  for (const uint32_t t : visible.triangle)
    if (t != GBuffer::kNoHit) ++pixels[t];
  std::vector<uint32_t> order;
  for (uint32_t t = 0; t < triangleCount; ++t)
    if (pixels[t] > 0) order.push_back(t);
  std::stable_sort(order.begin(), order.end(), [&](uint32_t a, uint32_t b) { return pixels[a] > pixels[b]; });
  return order;
}

inline constexpr std::ptrdiff_t kMinFacingSamples = 200;

// One clean light of each kind on the triangles `visible` shows, the most visible first, each
// with at least kMinFacingSamples samples of `visible` facing it (facingLightMask): inside a
// face (a float point where the face's facing() is 0, projecting strictly inside it), at the
// midpoint of one of its edges rounded to float (used only if that is exactly on the edge) and at
// one of its corners. Kinds for which no visible triangle gives a clean light are left out.
inline std::vector<GeometryLight> lightsOnGeometry(const Scene& scene, const GBuffer& visible) {
  const TriangleBoxes boxes(scene);
  // Enough samples of `visible` face the light to judge it.
  const auto seen = [&](const glm::vec3& x) {
    const std::vector<uint8_t> facing = facingLightMask(scene, visible, glm::vec4(x, 1.0f), scene.camera.position);
    return std::count(facing.begin(), facing.end(), uint8_t{1}) >= kMinFacingSamples;
  };
  std::vector<GeometryLight> lights;
  const std::vector<uint32_t> order = byVisibility(visible, scene.triangles.size());
  const auto find = [&](const char* where, auto candidate) {
    for (const uint32_t t : order) {
      const auto c = corners(scene, t);
      for (uint32_t k = 0; k < 3; ++k) {
        glm::vec3 x;
        // Triangle t holds x: it must have facing 0 there before the scan over all of them.
        if (candidate(t, c, k, x) && facingOf(scene, t, glm::vec4(x, 1.0f)) == 0 && seen(x) &&
            isClean(scene, boxes, x)) {
          lights.push_back({where, glm::vec4(x, 1.0f), t});
          return;
        }
      }
    }
  };
  find("in a face", [&](uint32_t t, const auto&, uint32_t k, glm::vec3& x) { return k == 0 && faceLight(scene, t, x); });
  find("on an edge", [&](uint32_t, const auto& c, uint32_t k, glm::vec3& x) {
    x = glm::vec3(0.5 * (glm::dvec3(c[k]) + glm::dvec3(c[(k + 1) % 3])));
    return x != c[k] && x != c[(k + 1) % 3] && onSegment(x, c[k], c[(k + 1) % 3]);
  });
  find("on a vertex", [&](uint32_t, const auto& c, uint32_t k, glm::vec3& x) {
    x = c[k];
    return true;
  });
  return lights;
}

}  // namespace sombra::test
