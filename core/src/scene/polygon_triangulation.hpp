#pragma once
// Splits a polygon into exactly n - 2 triangles, so that imported files have the triangle count
// "polygons fanned into triangles" of the scenes' README, degenerate polygons included (Assimp's
// own Triangulate step drops the triangles of polygons it cannot ear-clip).
#include <cstdint>
#include <glm/glm.hpp>
#include <vector>

namespace sombra {

// corners: the polygon's n >= 3 corners in order. Appends n - 2 triangles of corner numbers
// (0..n-1), each wound like the polygon. A simple polygon, convex or not, is cut into ears in the
// plane of its Newell normal, so the triangles cover exactly its area; whatever is left when no
// ear is found (a degenerate or self-intersecting polygon) is fanned from its first remaining corner.
void triangulatePolygon(const std::vector<glm::dvec3>& corners, std::vector<glm::uvec3>& triangles);

}  // namespace sombra
