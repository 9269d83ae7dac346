#pragma once
// A bounding-box tree over a scene's triangles for the renderer's per-frame questions about the
// camera: how far the nearest geometry is (the near plane), and whether an edge comes close to a
// segment (whether z-pass may count a view). Built once per scene; every answer is conservative:
// computed in double from the float coordinates, with the rounding of that arithmetic allowed
// for in the direction that keeps the caller safe.
#include <cstdint>
#include <functional>
#include <vector>

#include <glm/glm.hpp>

#include "sombra/scene/scene.hpp"

namespace sombra {

class TriangleTree {
 public:
  explicit TriangleTree(const Scene& scene);

  uint32_t triangleCount() const { return uint32_t(corners_.size() / 3); }

  // A lower bound on the distance from `point` to the nearest triangle (degenerate ones
  // included), within 1e-9 of it relatively; +infinity for a scene without triangles.
  double nearestDistance(const glm::dvec3& point) const;

  // Whether some triangle edge may come within `radius` (> 0) of the segment from `from` to
  // `to`.xyz / `to`.w, or, for `to`.w == 0, of the ray from `from` towards `to`.xyz: true whenever
  // the exact distance is at most `radius` (and possibly when it exceeds it by 1e-9 relatively, or
  // by 1e-12 of the coordinates' magnitude). With `counts`, only the edges for which
  // counts(triangle, corner) holds (the edge from the triangle's corner `corner` to the next) count.
  bool edgeNear(const glm::dvec3& from, const glm::dvec4& to, double radius,
                const std::function<bool(uint32_t triangle, uint32_t corner)>& counts = {}) const;

 private:
  struct Node {
    glm::dvec3 low, high;
    uint32_t first = 0;  // leaf: first triangle in order_; inner: index of the second child
    uint32_t count = 0;  // triangles of a leaf; 0 for an inner node (its first child follows it)
  };

  uint32_t build(uint32_t begin, uint32_t end, std::vector<glm::dvec3>& centroids);

  std::vector<glm::dvec3> corners_;  // three per triangle, in scene order
  std::vector<uint32_t> order_;      // triangles, grouped by leaf
  std::vector<Node> nodes_;          // nodes_[0] is the root
};

}  // namespace sombra
